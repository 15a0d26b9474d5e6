#include "Commands.h"
#include "Interrupt.h"
#include "ProgressReport.h"

#include "design/StabilityMap.h"
#include "io/DesignJson.h"
#include "model/Validation.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace prehensile::cli {

namespace {

/// PATH A B N of --x or --y: the path, the range and the steps, or why not.
bool parseAxis(const std::vector<std::string>& words, const char* option, MapAxis& axis, RunState& state)
{
    const bool four = words.size() == 4;
    const std::optional<double> from = four ? parseNumber(words[1]) : std::nullopt;
    const std::optional<double> to = four ? parseNumber(words[2]) : std::nullopt;
    const std::optional<double> steps = four ? parseNumber(words[3]) : std::nullopt;
    if (!from || !to || !steps) {
        std::cerr << "prehensile-cli: " << option
                  << ": expected PATH FROM TO STEPS (a parameter path, two numbers and a whole number), got";
        for (const std::string& w : words) {
            std::cerr << " " << w;
        }
        std::cerr << "\n";
        state.exitCode = BadInput;
        return false;
    }
    if (*steps != std::floor(*steps) || !(*steps >= 2 && *steps <= maxMapSteps)) {
        std::cerr << "prehensile-cli: " << option << ": expected a whole number of steps from 2 to " << maxMapSteps
                  << ", got " << words[3] << "\n";
        state.exitCode = BadInput;
        return false;
    }
    axis = {words[0], *from, *to, static_cast<int>(*steps)};
    return true;
}

/// Empty when some point of the map has an analysis that is not degenerate; otherwise why none has,
/// naming each step that failed and how often: "no point of the map has an analysis: re-balance
/// failed at 12 of 16 points, degenerate at 4".
std::string noAnalysisAnywhere(const StabilityMap& m)
{
    std::map<std::string, long> counts; // by word, in the words' order
    for (std::size_t k = 0; k < m.verdicts.size(); ++k) {
        const MapPointFailure failure = k < m.failures.size() ? m.failures[k] : MapPointFailure::None;
        if (failure == MapPointFailure::None && m.verdicts[k] != Verdict::Degenerate) {
            return {};
        }
        ++counts[failure == MapPointFailure::None ? "degenerate" : mapPointFailureName(failure)];
    }
    if (counts.size() == 1 && counts.begin()->first == "degenerate") {
        return "the grasp is degenerate at every point of the map";
    }
    std::string why = "no point of the map has an analysis:";
    bool first = true;
    for (const auto& [word, count] : counts) {
        why += (first ? " " : ", ") + word + " at " + std::to_string(count) +
               (first ? " of " + std::to_string(m.verdicts.size()) + " points" : "");
        first = false;
    }
    return why;
}

} // namespace

void addMapCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string file;
        std::vector<std::string> x;
        std::vector<std::string> y;
        std::string quantity = "lambda_min";
        std::string format = "csv";
        bool followOutline = false;
        bool reclose = false;
        bool rebalance = false;
        int threads = 0;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = addProjectCommand(
        app, "map",
        "A stability map: lambda_min (or another quantity) over the grid of two parameters, and its zero contour",
        options->file);
    cmd->add_option("--x", options->x,
                    "PATH FROM TO STEPS: the first parameter (as sweep's --param), its range and steps")
        ->expected(4)
        ->required();
    cmd->add_option("--y", options->y, "PATH FROM TO STEPS: the second parameter")->expected(4)->required();
    cmd->add_option("--quantity", options->quantity, "what is mapped")
        ->check(CLI::IsMember({"lambda_min", "lambda_2", "lambda_3", "margin", "epsilon", "valid"}));
    cmd->add_option("--format", options->format, "output format")->check(CLI::IsMember({"csv", "json"}));
    cmd->add_flag("--follow-outline", options->followOutline,
                  "re-apply the outline's curvatures at every point (contacts whose kappa_o follows it)");
    cmd->add_flag("--reclose", options->reclose, "keep the fingers closed on the object at every point");
    cmd->add_flag("--rebalance", options->rebalance, "balance the normal forces at every point");
    cmd->add_option("--threads", options->threads, "worker threads (default: one per hardware thread)")
        ->check(CLI::Range(0, 256));
    cmd->callback([options, &state]() {
        const std::optional<Grasp> grasp = loadForCommand(options->file, state);
        if (!grasp) {
            return;
        }
        MapAxis x;
        MapAxis y;
        if (!parseAxis(options->x, "--x", x, state) || !parseAxis(options->y, "--y", y, state)) {
            return;
        }
        MapOptions mapOptions;
        mapOptions.quantity = *mapQuantityFromName(options->quantity);
        mapOptions.followOutline = options->followOutline;
        mapOptions.reclose = options->reclose;
        mapOptions.rebalance = options->rebalance;
        mapOptions.threads = options->threads;
        // The map runs on its own thread while this one reports progress and watches for Ctrl-C;
        // a stopped map writes nothing.
        const Interrupt interrupt;
        std::atomic<long> pointsDone{0};
        mapOptions.cancel = &Interrupt::requested();
        mapOptions.pointsDone = &pointsDone;
        const long points = static_cast<long>(x.steps) * static_cast<long>(y.steps);
        std::future<StabilityMap> running = std::async(
            std::launch::async, [&grasp, &x, &y, &mapOptions] { return stabilityMap(*grasp, x, y, mapOptions); });
        ProgressReport progress(std::cerr, "map", "points", points, ::isatty(STDERR_FILENO) == 1);
        while (running.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
            progress.update(pointsDone.load());
        }
        progress.finish();
        const StabilityMap m = running.get();
        if (!m.ok) {
            std::cerr << "prehensile-cli: " << options->file << ": --" << m.error << "\n";
            state.exitCode = BadInput;
            return;
        }
        if (m.cancelled) {
            std::cerr << "prehensile-cli: map: stopped by Ctrl-C after " << pointsDone.load() << " of " << points
                      << " points; nothing written\n";
            state.exitCode = Interrupted;
            return;
        }
        if (options->format == "json") {
            writeMapJson(m, std::cout);
        } else {
            writeMapCsv(m, std::cout);
        }
        if (const std::string why = noAnalysisAnywhere(m); !why.empty()) {
            std::cerr << "prehensile-cli: " << options->file << ": " << why << "\n";
            state.exitCode = Degenerate;
        }
    });
}

} // namespace prehensile::cli
