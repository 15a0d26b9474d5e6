#include "Commands.h"

#include "collision/CloseHand.h"
#include "io/CloseHandJson.h"
#include "io/ProjectFile.h"
#include "model/Validation.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

namespace prehensile::cli {

void addCloseCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::string output;
        double squeeze = 0.0;
        double minimumForce = BalanceOptions{}.minimumForce;
        std::string format = "text";
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(
        app, "close",
        "Close the hand onto the object outline: each joint, base to tip, turns in its closing direction "
        "until a link touches or it reaches its limit; the contacts are placed where the pads touch and the "
        "forces balanced; writes the closed project and says what stopped each joint. Exits 1 when a "
        "finger cannot reach or links would collide",
        options->file);
    cmd->add_option("-o,--output", options->output, "closed project file to write")->required();
    cmd->add_option("--squeeze", options->squeeze,
                    "total of the normal forces after closing, N (> 0; default: the project's total)");
    cmd->add_option("--min-force", options->minimumForce, "smallest normal force, N (> 0)");
    cmd->add_option("--format", options->format,
                    "output format: text, or json (what each joint did and what stopped it, on stdout even when "
                    "nothing is written)")
        ->check(CLI::IsMember({"text", "json"}));
    cmd->callback([options, &state]() {
        if (!requirePositiveForce("--min-force", options->minimumForce, state)) {
            return;
        }
        // 0, the default, keeps the project's total.
        if (options->squeeze != 0.0 && !requirePositiveForce("--squeeze", options->squeeze, state)) {
            return;
        }
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        CloseHandOptions co;
        co.squeeze = options->squeeze;
        co.balanceOptions.minimumForce = options->minimumForce;
        const CloseHandResult r = closeHand(*grasp, co);
        const bool json = options->format == "json";
        if (!r.ok()) {
            for (const std::string& p : r.problems) {
                std::cerr << "prehensile-cli: " << options->file << ": " << p << "\n";
            }
            if (json) {
                std::cout << closeHandToJson(r, r.grasp ? *r.grasp : *grasp);
            } else if (!r.joints.empty()) {
                std::cerr << "prehensile-cli: what stopped each joint:\n";
                for (const ClosedJoint& j : r.joints) {
                    std::cerr << "  " << j.explanation << "\n";
                }
            }
            std::cerr << "prehensile-cli: nothing written\n";
            state.exitCode = Degenerate;
            return;
        }
        if (const SafeWriteResult written = saveProjectFile(options->output, *r.grasp); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        if (json) {
            std::cout << closeHandToJson(r, *r.grasp);
            return;
        }
        for (const ClosedJoint& j : r.joints) {
            const Joint& joint =
                r.grasp->fingers[static_cast<std::size_t>(j.finger)].joints[static_cast<std::size_t>(j.joint)];
            const bool revolute = joint.type == JointType::Revolute;
            const double unit = revolute ? 180.0 / std::numbers::pi : 1000.0;
            std::cout << formatted("%s.q0 = %.9g %s (%+.6g %s%s)\n", jointPath(j.finger, j.joint).c_str(), j.to * unit,
                                   revolute ? "deg" : "mm", (j.to - j.from) * unit, revolute ? "deg" : "mm",
                                   j.touched ? "" : ", no touch");
            std::cout << "  " << j.explanation << "\n";
        }
        if (r.createdContacts > 0) {
            std::cout << formatted("%d contact%s created where links touch\n", r.createdContacts,
                                   r.createdContacts == 1 ? "" : "s");
        }
    });
}

} // namespace prehensile::cli
