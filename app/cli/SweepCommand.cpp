#include "Commands.h"

#include "design/ParameterSweep.h"
#include "model/Validation.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace prehensile::cli {

namespace {

/// A margin cell: empty when there is none (not stable), inf when unbounded.
std::string marginCell(double margin)
{
    return std::isnan(margin) ? std::string() : std::isinf(margin) ? std::string("inf") : formatNumber(margin);
}

nlohmann::ordered_json marginJson(double margin)
{
    return std::isfinite(margin) ? nlohmann::ordered_json(margin) : nlohmann::ordered_json(nullptr);
}

void writeSweepCsv(const SweepResult& r, bool measures, std::ostream& out)
{
    out << "value,verdict,lambda_1,lambda_2,lambda_3,G_x,G_y,G_zeta"
        << (measures ? ",force_closed,epsilon_l1,margin_weakest,margin_counter_clockwise,margin_clockwise" : "")
        << "\n";
    for (const SweepPoint& p : r.points) {
        std::string line = formatNumber(p.value) + "," + verdictName(p.verdict);
        for (int k = 0; k < 3; ++k) {
            line += "," + (p.valid ? formatNumber(p.eigenvalues(k)) : std::string());
        }
        for (int k = 0; k < 3; ++k) {
            line += "," + (p.valid ? formatNumber(p.wrench(k)) : std::string());
        }
        if (measures) {
            line += std::string(",") + (p.forceClosed ? "1" : "0") + "," + formatNumber(p.epsilonL1) + "," +
                    marginCell(p.marginWeakest) + "," + marginCell(p.marginCounterClockwise) + "," +
                    marginCell(p.marginClockwise);
        }
        line += "\n";
        out << line;
    }
}

/// Streamed point by point: a million-point sweep costs its points, not a JSON tree of them.
void writeSweepJson(const SweepResult& r, bool measures, std::ostream& out)
{
    using Json = nlohmann::ordered_json;
    out << "{\n  \"parameter\": " << Json(r.path).dump() << ",\n  \"unit\": " << Json(r.unit).dump()
        << ",\n  \"current_value\": " << Json(r.currentValue).dump() << ",\n  \"points\": [";
    for (std::size_t k = 0; k < r.points.size(); ++k) {
        const SweepPoint& p = r.points[k];
        Json e;
        e["value"] = p.value;
        e["verdict"] = verdictName(p.verdict);
        e["eigenvalues"] = p.valid ? Json{p.eigenvalues(0), p.eigenvalues(1), p.eigenvalues(2)} : Json(nullptr);
        e["wrench"] = p.valid ? Json{p.wrench(0), p.wrench(1), p.wrench(2)} : Json(nullptr);
        if (measures) {
            // A margin of null: none (not stable there) or unbounded; margin_available tells which.
            e["force_closed"] = p.forceClosed;
            e["epsilon_l1"] = p.epsilonL1;
            e["margin_available"] = !std::isnan(p.marginWeakest);
            e["margin_weakest"] = marginJson(p.marginWeakest);
            e["margin_counter_clockwise"] = marginJson(p.marginCounterClockwise);
            e["margin_clockwise"] = marginJson(p.marginClockwise);
        }
        out << (k == 0 ? "\n    " : ",\n    ") << e.dump();
    }
    out << (r.points.empty() ? "]" : "\n  ]") << ",\n  \"zero_crossings\": [";
    for (std::size_t k = 0; k < r.zeroCrossings.size(); ++k) {
        const ZeroCrossing& z = r.zeroCrossings[k];
        const Json e = {{"value", z.value}, {"stability", z.stabilityLost ? "lost" : "regained"}};
        out << (k == 0 ? "\n    " : ",\n    ") << e.dump();
    }
    out << (r.zeroCrossings.empty() ? "]" : "\n  ]") << "\n}\n";
}

} // namespace

void addSweepCommand(CLI::App& app, RunState& state)
{
    struct Options : CurveOptions {
        std::string param;
        double from = 0.0;
        double to = 0.0;
        bool measures = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(app, "sweep",
                                      "Eigenvalues of H^fs, verdict and wrench G^fs while one parameter "
                                      "runs over a range, and where lambda_1 crosses zero",
                                      options->file);
    cmd->add_option("--param", options->param, "path of the parameter, e.g. fingers[0].joints[1].contacts[0].kappa_o")
        ->required();
    cmd->add_option("--from", options->from, "first value (SI units)")->required();
    cmd->add_option("--to", options->to, "last value (SI units)")->required();
    cmd->add_option("--steps", options->steps, "number of values, both ends included (2 to 1000000)")
        ->required()
        ->check(CLI::Range(2, 1000000));
    cmd->add_option("--format", options->format, "output format")->check(CLI::IsMember({"csv", "json"}));
    cmd->add_flag("--measures", options->measures,
                  "also force closure, epsilon L1 and the load margins (weakest force, moments) at every value");
    cmd->callback([options, &state]() {
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        // Every value of the range must be a number: NaN, infinity or a span beyond double range
        // would print NaN and inf rows.
        if (!std::isfinite(options->from) || !std::isfinite(options->to) ||
            !std::isfinite(options->to - options->from)) {
            std::cerr << "prehensile-cli: --from/--to: expected finite numbers whose difference is finite, got from "
                      << formatNumber(options->from) << " to " << formatNumber(options->to) << "\n";
            state.exitCode = BadInput;
            return;
        }
        SweepOptions sweepOptions;
        sweepOptions.measures = options->measures;
        const SweepResult r =
            sweepParameter(*grasp, options->param, options->from, options->to, options->steps, sweepOptions);
        if (!r.ok) {
            std::cerr << "prehensile-cli: " << options->file << ": --param " << r.error << "\n";
            state.exitCode = BadInput;
            return;
        }
        if (options->format == "json") {
            writeSweepJson(r, options->measures, std::cout);
        } else {
            writeSweepCsv(r, options->measures, std::cout);
        }
        bool any = false;
        for (const SweepPoint& p : r.points) {
            any = any || p.valid;
        }
        if (!any) {
            std::cerr << "prehensile-cli: " << options->file << ": the grasp is degenerate at every value of " << r.path
                      << "\n";
            state.exitCode = Degenerate;
        }
    });
}

} // namespace prehensile::cli
