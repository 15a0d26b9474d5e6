#include "Commands.h"

#include "io/AnalysisJson.h"
#include "io/FullMarginJson.h"
#include "mechanics/Analysis.h"
#include "model/PartPath.h"
#include "model/Validation.h"
#include "quality/FullLoadMargin.h"
#include "quality/LoadMargin.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

namespace prehensile::cli {

namespace {

std::string contactName(const LoadMargin& m, int c)
{
    if (c < 0) {
        return "";
    }
    const ContactRef& r = m.contacts[static_cast<std::size_t>(c)];
    return contactPath(r.finger, r.joint, r.contact);
}

std::string marginCell(double margin)
{
    return std::isfinite(margin) ? formatNumber(margin) : "inf";
}

/// The full model's cells of a row (with --nonlinear): margin, ends_at, end, contact.
std::string fullCells(const LoadMargin& m, const FullMarginDirection& d)
{
    if (d.end == FullMarginEnd::NotReached) {
        return ",," + std::string(fullMarginEndName(d.end)) + ",";
    }
    return "," + formatNumber(d.margin) + "," + marginCell(d.endsAt) + "," + fullMarginEndName(d.end) + "," +
           contactName(m, d.contact);
}

std::string marginToCsv(const LoadMargin& m, const FullLoadMargin* full)
{
    std::string out = "direction,angle_deg,margin,unit,first_contact";
    out += full != nullptr ? ",full_margin,full_ends_at,full_end,full_contact\n" : "\n";
    for (std::size_t k = 0; k < m.forces.size(); ++k) {
        const MarginDirection& d = m.forces[k];
        out += "force," + formatNumber(d.angle * 180.0 / std::numbers::pi) + "," + marginCell(d.margin) + ",N," +
               contactName(m, d.firstContact) + (full != nullptr ? fullCells(m, full->forces[k]) : "") + "\n";
    }
    out += "moment_counter_clockwise,," + marginCell(m.counterClockwise.margin) + ",Nm," +
           contactName(m, m.counterClockwise.firstContact) +
           (full != nullptr ? fullCells(m, full->counterClockwise) : "") + "\n";
    out += "moment_clockwise,," + marginCell(m.clockwise.margin) + ",Nm," + contactName(m, m.clockwise.firstContact) +
           (full != nullptr ? fullCells(m, full->clockwise) : "") + "\n";
    return out;
}

nlohmann::ordered_json checkJson(const MarginCheck& c)
{
    using Json = nlohmann::ordered_json;
    Json j;
    j["angle"] = std::isnan(c.direction.angle) ? Json(nullptr) : Json(c.direction.angle);
    j["wrench"] = Json{c.direction.wrench.x(), c.direction.wrench.y(), c.direction.wrench.z()};
    j["margin"] = std::isfinite(c.direction.margin) ? Json(c.direction.margin) : Json(nullptr);
    Json points = Json::array();
    for (const MarginCheckPoint& p : c.points) {
        Json e;
        e["fraction"] = p.fraction;
        e["load"] = p.load;
        e["ok"] = p.ok;
        if (p.ok) {
            e["linear_force"] = p.linearForce;
            e["force"] = p.force;
            e["relative_difference"] = p.relativeDifference;
        } else {
            e["message"] = p.message;
        }
        points.push_back(e);
    }
    j["points"] = points;
    j["agrees_up_to"] = c.agreesUpTo;
    j["nonlinear_margin"] = std::isnan(c.nonlinearMargin) ? Json(nullptr) : Json(c.nonlinearMargin);
    j["nonlinear_failure"] = std::isnan(c.nonlinearMargin) ? Json(nullptr)
                             : c.nonlinearLetsGo           ? Json("contact lets go")
                                                           : Json("equilibrium lost");
    j["note"] = c.note;
    return j;
}

} // namespace

void addMarginCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        int directions = 360;
        std::string format = "csv";
        bool check = false;
        bool nonlinear = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(
        app, "margin",
        "Load margin: the largest force along each direction (and moment either way) before the first "
        "contact lets go, from the linear stiffness model; the polar curve as CSV or JSON",
        options->file);
    cmd->add_option("--directions", options->directions,
                    "number of force directions, evenly spaced from 0 deg (base frame; 4 to 100000)")
        ->check(CLI::Range(4, 100000));
    cmd->add_option("--format", options->format, "output format")->check(CLI::IsMember({"csv", "json"}));
    cmd->add_flag("--check", options->check,
                  "check the linear margin against the energy minimum under the load (weakest force direction and "
                  "both moments): how far it holds to 1e-3 and where the full energy fails; needs --format json");
    cmd->add_flag("--nonlinear", options->nonlinear,
                  "also the full model's margin at the same directions (continuation in the energy to 1e-3): CSV "
                  "columns full_margin, full_ends_at, full_end, full_contact; JSON key nonlinear");
    cmd->callback([options, &state]() {
        if (options->check && options->format != "json") {
            std::cerr << "prehensile-cli: --check: needs --format json (the check is a nested report)\n";
            state.exitCode = BadInput;
            return;
        }
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        const Analysis a = analyze(*grasp, AnalysisOptions{.sensitivities = false, .tolerances = {}});
        const LoadMargin m = loadMargin(*grasp, a, options->directions);
        if (!m.ok) {
            std::cerr << "prehensile-cli: " << options->file << ": no load margin: " << m.error << "\n";
            state.exitCode = Degenerate;
            return;
        }
        FullLoadMargin full;
        if (options->nonlinear) {
            FullMarginOptions fo;
            fo.directions = options->directions;
            fo.refine = false; // the ring only: a row per direction beside the linear margin
            full = fullLoadMargin(*grasp, a, m, fo);
            if (!full.ok) {
                std::cerr << "prehensile-cli: " << options->file << ": no full-model margin: " << full.error << "\n";
                state.exitCode = Degenerate;
                return;
            }
        }
        if (options->format == "csv") {
            std::cout << marginToCsv(m, options->nonlinear ? &full : nullptr);
            return;
        }
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(marginToJson(m, -1, true));
        if (options->nonlinear) {
            j["nonlinear"] = nlohmann::ordered_json::parse(fullMarginToJson(full, m, -1, true));
        }
        if (options->check) {
            const std::vector<double> fractions{1e-4, 1e-3, 1e-2, 0.1, 0.3, 0.5};
            nlohmann::ordered_json checks = nlohmann::ordered_json::array();
            for (const MarginDirection* d : {&m.weakest, &m.counterClockwise, &m.clockwise}) {
                checks.push_back(checkJson(checkMargin(*grasp, a, m, *d, fractions)));
            }
            j["check"] = checks;
        }
        std::cout << j.dump(2) << "\n";
    });
}

} // namespace prehensile::cli
