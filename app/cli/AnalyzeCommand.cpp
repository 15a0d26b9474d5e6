#include "Commands.h"

#include "collision/LayoutFinding.h"
#include "io/AnalysisJson.h"
#include "io/FullMarginJson.h"
#include "mechanics/Analysis.h"
#include "quality/FullLoadMargin.h"
#include "quality/LoadMargin.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace prehensile::cli {

void addAnalyzeCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::string format = "text";
        bool noSensitivities = false;
        bool requireValidLayout = false;
        bool nonlinearMargin = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(app, "analyze",
                                      "Wrench G^fs, stiffness H^fs, eigenvalues, verdict, joint torques "
                                      "and sensitivities of a grasp project",
                                      options->file);
    cmd->alias("analyse"); // the documented alias (docs/cli.md, "Spelling")
    cmd->add_option("--format", options->format, "output format")->check(CLI::IsMember({"text", "json"}));
    cmd->add_flag("--no-sensitivities", options->noSensitivities, "skip the sensitivities");
    cmd->add_flag("--require-valid-layout", options->requireValidLayout,
                  "exit 1 when the layout checks find an error (or cannot run): the grasp cannot exist as drawn");
    cmd->add_flag("--nonlinear-margin", options->nonlinearMargin,
                  "also the load margin in the full energy (36 force directions and both moments, to 1e-3): "
                  "where the object loses its stable equilibrium or a contact lets go; JSON key nonlinear_margin");
    cmd->callback([options, &state]() {
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        AnalysisOptions ao;
        ao.sensitivities = !options->noSensitivities;
        const Analysis a = analyze(*grasp, ao);
        if (!options->nonlinearMargin) {
            std::cout << (options->format == "json" ? analysisToJson(a, *grasp) : analysisToText(a, *grasp));
        } else {
            const LoadMargin linear = loadMargin(*grasp, a, 360);
            const FullLoadMargin full = fullLoadMargin(*grasp, a, linear);
            if (options->format == "json") {
                nlohmann::ordered_json j = nlohmann::ordered_json::parse(analysisToJson(a, *grasp));
                j["nonlinear_margin"] = nlohmann::ordered_json::parse(fullMarginToJson(full, linear, -1, true));
                std::cout << j.dump(2) << "\n";
            } else {
                std::cout << analysisToText(a, *grasp) << fullMarginText(full, linear) << "\n";
            }
        }
        if (!a.valid()) {
            for (const GraspProblem& p : a.problems) {
                std::cerr << "prehensile-cli: " << options->file << ": " << p.message << "\n";
            }
            state.exitCode = Degenerate;
        }
        if (options->requireValidLayout) {
            const LayoutSummary layout = summarizeLayout(checkLayout(*grasp));
            if (layout.errors > 0 || layout.incomplete) {
                std::cerr << "prehensile-cli: " << options->file << ": layout invalid: " << layoutSummaryText(layout)
                          << " (prehensile-cli check " << options->file << " lists them)\n";
                state.exitCode = Degenerate;
            }
        }
    });
}

} // namespace prehensile::cli
