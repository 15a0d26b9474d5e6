// prehensile-cli: headless analysis of grasp projects. Links the core only; needs no display.
#include "Commands.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "io/ProjectFile.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

namespace prehensile::cli {

bool requirePositiveForce(const char* option, double value, RunState& state)
{
    if (value > 0.0 && std::isfinite(value)) {
        return true;
    }
    std::cerr << "prehensile-cli: " << option << ": expected a number > 0 N, got " << value << "\n";
    state.exitCode = BadInput;
    return false;
}

std::optional<Grasp> loadForCommand(const std::string& path, RunState& state)
{
    LoadResult r = loadProjectFile(path);
    if (!r.ok()) {
        // The loader's message names the file ("cannot open \"x\": ...", "x: line 4, column 10: ...").
        std::cerr << "prehensile-cli: " << r.error.message << "\n";
        state.exitCode = BadInput;
        return std::nullopt;
    }
    for (const std::string& note : r.notes) {
        std::cerr << "prehensile-cli: " << path << ": note: " << note << "\n";
    }
    return std::move(r.grasp);
}

std::optional<double> parseNumber(const std::string& word)
{
    // strtod, every character used; hexadecimal refused (0x10 is not how a value is written
    // here). A subnormal number is a number; one beyond the double range is not.
    if (word.empty() || word.find_first_of("xXpP") != std::string::npos) {
        return std::nullopt;
    }
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || (errno == ERANGE && std::isinf(v))) {
        return std::nullopt;
    }
    return v;
}

} // namespace prehensile::cli

int main(int argc, char** argv)
{
    using namespace prehensile::cli;
    CLI::App app{"Prehensile: stability of frictionless planar enveloping grasps.\n"
                 "Exit status: 0 success, 1 degenerate grasp or failed check, 2 bad input."};
    app.name("prehensile-cli");
    app.require_subcommand(1);
    RunState state;
    addAnalyzeCommand(app, state);
    addCheckCommand(app, state);
    addBalanceCommand(app, state);
    addCloseCommand(app, state);
    addSweepCommand(app, state);
    addModeEnergyCommand(app, state);
    addMarginCommand(app, state);
    addMapCommand(app, state);
    addOptimiseCommand(app, state);
    addBatchCommand(app, state);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return BadInput;
    }
    return state.exitCode;
}
