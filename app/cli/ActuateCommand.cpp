#include "Commands.h"

#include "collision/Actuate.h"
#include "io/AnalysisJson.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "model/PartPath.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace prehensile::cli {

namespace {

const char* causeName(ActuatedJoint::Cause cause)
{
    switch (cause) {
    case ActuatedJoint::Cause::Touch:
        return "touch";
    case ActuatedJoint::Cause::Limit:
        return "limit";
    case ActuatedJoint::Cause::Free:
        break;
    }
    return "free";
}

/// The closing and the analysis as JSON (docs/cli.md, "actuate").
std::string actuateJson(const ActuateResult& r, const Analysis* a, const Grasp& closed)
{
    nlohmann::ordered_json j;
    j["closed"] = r.ok();
    j["problems"] = r.problems;
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (const ActuatedJoint& aj : r.joints) {
        nlohmann::ordered_json o;
        o["path"] = jointPath(aj.finger, aj.joint);
        o["from"] = aj.from;
        o["to"] = aj.to;
        o["held_at"] = aj.heldAt;
        o["cause"] = causeName(aj.cause);
        o["touching"] = aj.touchingLink >= 0 ? nlohmann::ordered_json(jointPath(aj.finger, aj.touchingLink))
                                             : nlohmann::ordered_json();
        joints.push_back(o);
    }
    j["joints"] = joints;
    j["created_contacts"] = r.createdContacts;
    j["ejection"] = r.ejection ? nlohmann::ordered_json(r.ejection->message) : nlohmann::ordered_json();
    j["analysis"] = a != nullptr ? nlohmann::ordered_json::parse(analysisToJson(*a, closed)) : nlohmann::ordered_json();
    return j.dump(2) + "\n";
}

} // namespace

void addActuateCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::string output;
        std::optional<double> tension;
        std::optional<int> tendon;
        std::string format = "text";
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "actuate", "Close the actuated fingers as their tendons pull against the return springs: the tension grows "
                   "from zero, a link that touches holds its joint and those before it while the joints after it "
                   "wrap on; the contacts are made where the profiles touch, the forces computed and the grasp "
                   "analysed; writes the closed project. Exits 1 when the hand cannot close or the object is "
                   "ejected (a computed force not positive; the closed project is still written)");
    cmd->add_option("FILE", options->file, "project file (.grasp.json)")->required();
    cmd->add_option("-o,--output", options->output, "closed project file to write")->required();
    cmd->add_option("--tension", options->tension,
                    "the tendon's tension at the end of the closing, N (>= 0; default: each tendon's own)");
    cmd->add_option("--tendon", options->tendon,
                    "which tendon of each finger --tension sets, its index (needed when a finger has several)");
    cmd->add_option("--format", options->format,
                    "output format: text, or json (what each joint did, the ejection and the analysis)")
        ->check(CLI::IsMember({"text", "json"}));
    cmd->callback([options, &state]() {
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        ActuateOptions ao;
        ao.tension = options->tension;
        ao.tendon = options->tendon;
        const ActuateResult r = actuate(*grasp, ao);
        const bool json = options->format == "json";
        if (!r.ok()) {
            for (const std::string& p : r.problems) {
                std::cerr << "prehensile-cli: " << options->file << ": " << p << "\n";
            }
            if (json) {
                std::cout << actuateJson(r, nullptr, r.grasp ? *r.grasp : *grasp);
            }
            std::cerr << "prehensile-cli: nothing written\n";
            const bool badOption = r.problems.size() == 1 && r.problems.front().starts_with("--");
            state.exitCode = badOption ? BadInput : Degenerate;
            return;
        }
        if (const SafeWriteResult written = saveProjectFile(options->output, *r.grasp); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        const Analysis a = analyze(*r.grasp);
        if (json) {
            std::cout << actuateJson(r, &a, *r.grasp);
        } else {
            for (const std::string& line : describeActuation(*r.grasp, r)) {
                std::cout << line << "\n";
            }
            if (r.createdContacts > 0) {
                std::cout << formatted("%d contact%s created where links touch\n", r.createdContacts,
                                       r.createdContacts == 1 ? "" : "s");
            }
            std::cout << analysisToText(a, *r.grasp);
        }
        if (r.ejection) {
            std::cerr << "prehensile-cli: " << options->file << ": " << r.ejection->message << "\n";
            state.exitCode = Degenerate;
        }
    });
}

} // namespace prehensile::cli
