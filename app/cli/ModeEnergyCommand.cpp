#include "Commands.h"

#include "mechanics/Analysis.h"
#include "mechanics/ModeEnergyCurve.h"
#include "model/Validation.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace prehensile::cli {

namespace {

std::string curveToCsv(const ModeEnergyCurve& c)
{
    std::string out = "amplitude,energy,quadratic\n";
    for (const ModeEnergyPoint& p : c.points) {
        out += formatNumber(p.amplitude) + "," + formatNumber(p.energy) + "," + formatNumber(p.quadratic) + "\n";
    }
    return out;
}

std::string curveToJson(const ModeEnergyCurve& c, bool firstOrder)
{
    using Json = nlohmann::ordered_json;
    Json j;
    j["mode"] = c.mode + 1;
    j["eigenvalue"] = c.eigenvalue;
    j["eigenvector"] = Json{c.eigenvector(0), c.eigenvector(1), c.eigenvector(2)};
    j["finger_motion"] = firstOrder ? "first order" : "minimised";
    Json points = Json::array();
    for (const ModeEnergyPoint& p : c.points) {
        Json e;
        e["amplitude"] = p.amplitude;
        e["energy"] = p.energy;
        e["quadratic"] = p.quadratic;
        if (!firstOrder) {
            e["iterations"] = p.iterations;
            e["relative_gradient"] = p.relativeGradient;
        }
        points.push_back(e);
    }
    j["points"] = points;
    return j.dump(2) + "\n";
}

} // namespace

void addModeEnergyCommand(CLI::App& app, RunState& state)
{
    struct Options : CurveOptions {
        int mode = 1;
        double amplitude = 0.0;
        bool firstOrder = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(app, "mode-energy",
                                      "Energy U^fs(a v_P) - U^fs(0) along eigenmode P of H^fs, with "
                                      "the fingers' (alpha, beta) minimised, against 1/2 lambda_P a^2",
                                      options->file);
    cmd->add_option("--mode", options->mode,
                    "P: 1, 2 or 3, the P-th eigenvalue in ascending order (the P-th entry of analyze's eigenvalues)")
        ->required()
        ->check(CLI::Range(1, 3));
    cmd->add_option("--amplitude", options->amplitude, "A > 0: amplitudes run over [-A, A] (units of v_P: m, m, rad)")
        ->required()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--steps", options->steps, "number of amplitudes, both ends included (2 to 1000000)")
        ->required()
        ->check(CLI::Range(2, 1000000));
    cmd->add_option("--format", options->format, "output format")->check(CLI::IsMember({"csv", "json"}));
    cmd->add_flag("--first-order", options->firstOrder,
                  "let the fingers follow at first order, (alpha, beta) = Q_i^T eps, eq. (30), instead of minimising");
    cmd->callback([options, &state]() {
        if (!(options->amplitude > 0.0) || !std::isfinite(options->amplitude)) {
            std::cerr << "prehensile-cli: --amplitude: expected a finite number > 0, got "
                      << formatNumber(options->amplitude) << "\n";
            state.exitCode = BadInput;
            return;
        }
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        const Analysis a = analyze(*grasp, AnalysisOptions{.sensitivities = false, .tolerances = {}});
        if (!a.valid()) {
            for (const GraspProblem& p : a.problems) {
                std::cerr << "prehensile-cli: " << options->file << ": " << p.message << "\n";
            }
            state.exitCode = Degenerate;
            return;
        }
        ModeEnergyOptions mo;
        mo.firstOrder = options->firstOrder;
        const ModeEnergyCurve c = modeEnergyCurve(*grasp, a, options->mode - 1, options->amplitude, options->steps, mo);
        if (!c.ok) {
            std::cerr << "prehensile-cli: " << options->file << ": mode " << options->mode << ": " << c.message << "\n";
            state.exitCode = Degenerate;
            return;
        }
        std::cout << (options->format == "json" ? curveToJson(c, options->firstOrder) : curveToCsv(c));
    });
}

} // namespace prehensile::cli
