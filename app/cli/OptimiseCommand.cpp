#include "Commands.h"

#include "design/Optimise.h"
#include "io/DesignJson.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"
#include "model/Validation.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace prehensile::cli {

namespace {

/// PATH LOWER UPPER of one --param, or why not.
bool parseParameter(const std::vector<std::string>& words, DesignParameter& p, RunState& state)
{
    const std::optional<double> lower = words.size() == 3 ? parseNumber(words[1]) : std::nullopt;
    const std::optional<double> upper = words.size() == 3 ? parseNumber(words[2]) : std::nullopt;
    if (!lower || !upper) {
        std::cerr << "prehensile-cli: --param: expected PATH LOWER UPPER (a parameter path and two numbers), got";
        for (const std::string& w : words) {
            std::cerr << " " << w;
        }
        std::cerr << "\n";
        state.exitCode = BadInput;
        return false;
    }
    p = {words[0], *lower, *upper};
    return true;
}

} // namespace

void addOptimiseCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::vector<std::vector<std::string>> parameters;
        std::string objective = "lambda_min";
        std::string method = "mma";
        std::string output;
        std::string report;
        int starts = OptimiseOptions{}.starts;
        int evaluations = OptimiseOptions{}.maxEvaluations;
        double minimumForce = 0.0;
        double rho = 0.0;
        bool followOutline = false;
        bool reclose = false;
        bool rebalance = false;
        bool cleanLayout = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(
        app, "optimize",
        "Optimise a design: the parameters within their bounds that maximise the unit-free lambda_min "
        "(or the load margin, or epsilon) under the constraints; prints a JSON report and writes the "
        "best design when it meets every constraint",
        options->file);
    cmd->alias("optimise"); // the documented alias (docs/cli.md, "Spelling")
    cmd->add_option("--param", options->parameters, "PATH LOWER UPPER: a parameter (as sweep's) and its bounds; repeat")
        ->expected(3)
        ->required();
    cmd->add_option("--objective", options->objective, "what is raised")
        ->check(CLI::IsMember({"lambda_min", "margin", "epsilon"}));
    cmd->add_option("--method", options->method,
                    "mma or slsqp (gradients), cobyla (derivative-free), multistart (several starts)")
        ->check(CLI::IsMember({"mma", "slsqp", "cobyla", "multistart"}));
    cmd->add_option("--starts", options->starts, "starts of multistart, the design's own among them");
    cmd->add_option("--evaluations", options->evaluations, "most evaluations of the design");
    CLI::Option* minimumForce =
        cmd->add_option("--min-force", options->minimumForce, "constraint: every normal force at least this, N");
    CLI::Option* rho = cmd->add_option("--rho", options->rho,
                                       "characteristic length of the unit-free stiffness, m (default: epsilon's)");
    cmd->add_flag("--follow-outline", options->followOutline,
                  "re-apply the outline's curvatures at every evaluation (contacts whose kappa_o follows it)");
    cmd->add_flag("--reclose", options->reclose, "keep the fingers closed on the object at every evaluation");
    cmd->add_flag("--rebalance", options->rebalance, "balance the normal forces at every evaluation (equilibrium)");
    cmd->add_flag("--clean-layout", options->cleanLayout, "constraint: the layout check finds no error");
    cmd->add_option("-o,--output", options->output, "project file to write the best design to (only when feasible)");
    cmd->add_option("--report", options->report, "write the JSON report here instead of standard output");
    cmd->callback([options, minimumForce, rho, &state]() {
        OptimiseOptions o;
        o.objective = *designObjectiveFromName(options->objective);
        o.method = *optimiserMethodFromName(options->method);
        o.starts = options->starts;
        o.maxEvaluations = options->evaluations;
        o.steps.followOutline = options->followOutline;
        o.steps.reclose = options->reclose;
        o.steps.rebalance = options->rebalance;
        o.cleanLayout = options->cleanLayout;
        // Given is given: 0 is a value to refuse, not "unset".
        if (minimumForce->count() > 0) {
            o.minimumNormalForce = options->minimumForce;
        }
        if (rho->count() > 0) {
            o.characteristicLength = options->rho;
        }
        if (!reportHasItsOwnFile(options->report, options->file, options->output, state)) {
            return;
        }
        std::vector<DesignParameter> parameters;
        for (const std::vector<std::string>& words : options->parameters) {
            DesignParameter p;
            if (!parseParameter(words, p, state)) {
                return;
            }
            parameters.push_back(p);
        }
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        const OptimiseResult r = optimiseDesign(*grasp, parameters, o);
        if (!r.ok) {
            // The core names its options in words; here they are the command's.
            std::string error = r.error;
            for (const auto& [word, option] :
                 {std::pair{"minimum normal force:", "--min-force:"}, std::pair{"characteristic length:", "--rho:"},
                  std::pair{"param:", "--param:"}, std::pair{"evaluations:", "--evaluations:"},
                  std::pair{"starts:", "--starts:"}}) {
                if (error.starts_with(word)) {
                    error = option + error.substr(std::string(word).size());
                }
            }
            std::cerr << "prehensile-cli: " << options->file << ": " << error << "\n";
            state.exitCode = BadInput;
            return;
        }
        const std::string text = optimiseReport(r).dump(2) + "\n";
        if (options->report.empty()) {
            std::cout << text;
        } else if (const SafeWriteResult written = writeFileSafely(options->report, text); !written.ok()) {
            std::cerr << "prehensile-cli: " << written.error << "\n";
            state.exitCode = WriteFailed;
            return;
        }
        std::cerr << "prehensile-cli: " << options->file << ": " << r.message << "\n";
        if (!r.feasible || !r.grasp) {
            if (!options->output.empty()) {
                std::cerr << "prehensile-cli: " << options->output
                          << ": not written (no design meets the constraints)\n";
            }
            state.exitCode = Degenerate;
            return;
        }
        if (!options->output.empty()) {
            // Written safely: the file named by -o, which may be the input itself, keeps its bytes
            // on a full disk or in a read-only folder.
            if (const SafeWriteResult written = saveProjectFile(options->output, *r.grasp); !written.ok()) {
                std::cerr << "prehensile-cli: " << written.error << "\n";
                state.exitCode = WriteFailed;
            }
        }
    });
}

} // namespace prehensile::cli
