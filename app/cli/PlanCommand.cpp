#include "Commands.h"

#include "design/GraspPlanner.h"
#include "io/PlanJson.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

namespace prehensile::cli {

void addPlanCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::string objective = "lambda";
        int candidates = PlanOptions{}.candidates;
        std::vector<double> x;
        std::vector<double> y;
        std::vector<double> theta;
        std::vector<double> squeeze;
        std::uint32_t seed = PlanOptions{}.seed;
        int threads = 0;
        std::string output;
        std::string report;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(
        app, "plan",
        "Plan a grasp: search the object's pose against the hand (x, y, theta) and the squeeze round the "
        "project's pose, close the hand and balance the forces at each candidate, and write the best "
        "stable, layout-valid grasp by the unit-free lambda_min (or the load margin, or epsilon). "
        "Exits 1 when no candidate is one, naming why",
        options->file);
    cmd->add_option("--objective", options->objective, "what ranks the candidates")
        ->check(CLI::IsMember({"lambda", "lambda_min", "margin", "epsilon"}));
    cmd->add_option("--candidates", options->candidates, "candidates closed and analysed in all (1 to 100000)");
    cmd->add_option("--x", options->x, "LOWER UPPER: offsets of the object's x searched, m (default -0.005 0.005)")
        ->expected(2);
    cmd->add_option("--y", options->y, "LOWER UPPER: offsets of the object's y searched, m (default -0.005 0.005)")
        ->expected(2);
    cmd->add_option("--theta", options->theta,
                    "LOWER UPPER: offsets of the object's angle searched, rad (default -0.5236 0.5236)")
        ->expected(2);
    cmd->add_option("--squeeze", options->squeeze,
                    "LOWER UPPER: the total normal force searched, N (default: the project's total, fixed)")
        ->expected(2);
    cmd->add_option("--seed", options->seed, "shifts the sampling of the box; the same seed, the same plan");
    cmd->add_option("--threads", options->threads, "worker threads (0: one per hardware thread)");
    cmd->add_option("-o,--output", options->output, "project file to write the best grasp to")->required();
    cmd->add_option("--report", options->report, "JSON report of every candidate to write");
    cmd->callback([options, &state]() {
        PlanOptions o;
        o.objective = options->objective == "margin"    ? DesignObjective::LoadMargin
                      : options->objective == "epsilon" ? DesignObjective::EpsilonL1
                                                        : DesignObjective::LambdaMin;
        o.candidates = options->candidates;
        o.seed = options->seed;
        o.threads = options->threads;
        if (options->x.size() == 2) {
            o.lowerOffset.x = options->x[0];
            o.upperOffset.x = options->x[1];
        }
        if (options->y.size() == 2) {
            o.lowerOffset.y = options->y[0];
            o.upperOffset.y = options->y[1];
        }
        if (options->theta.size() == 2) {
            o.lowerOffset.theta = options->theta[0];
            o.upperOffset.theta = options->theta[1];
        }
        if (options->squeeze.size() == 2) {
            o.squeezeLower = options->squeeze[0];
            o.squeezeUpper = options->squeeze[1];
        }
        if (!reportHasItsOwnFile(options->report, options->file, options->output, state)) {
            return;
        }
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        const PlanResult r = planGrasp(*grasp, o);
        if (!r.ok) {
            // The core names its options in words; here they are the command's.
            std::string error = r.error;
            for (const auto& [word, option] :
                 {std::pair{"candidates:", "--candidates:"}, std::pair{"bounds of x:", "--x:"},
                  std::pair{"bounds of y:", "--y:"}, std::pair{"bounds of theta:", "--theta:"},
                  std::pair{"squeeze:", "--squeeze:"}, std::pair{"threads:", "--threads:"}}) {
                if (error.starts_with(word)) {
                    error = option + error.substr(std::string(word).size());
                }
            }
            std::cerr << "prehensile-cli: " << options->file << ": " << error << "\n";
            state.exitCode = BadInput;
            return;
        }
        if (!options->report.empty()) {
            const std::string text = planReport(r).dump(2) + "\n";
            if (const SafeWriteResult written = writeFileSafely(options->report, text); !written.ok()) {
                std::cerr << "prehensile-cli: " << written.error << "\n";
                state.exitCode = WriteFailed;
                return;
            }
        }
        if (!r.found || r.grasps.empty()) {
            std::cerr << "prehensile-cli: " << options->file << ": " << r.message << "\n";
            std::cerr << "prehensile-cli: " << options->output << ": not written (no stable valid grasp found)\n";
            state.exitCode = Degenerate;
            return;
        }
        // Written safely: the file named by -o, which may be the input itself, keeps its bytes
        // on a full disk or in a read-only folder.
        if (const SafeWriteResult written = saveProjectFile(options->output, r.grasps.front()); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        std::cout << r.message << "\n";
    });
}

} // namespace prehensile::cli
