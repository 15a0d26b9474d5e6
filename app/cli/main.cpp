// prehensile-cli: headless analysis of grasp projects. Links the core only; needs no display.
#include "Commands.h"
#include "StandardOutput.h"

#include "io/ProjectFile.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

CLI::App* addProjectCommand(CLI::App& app, const std::string& name, const std::string& description, std::string& file)
{
    CLI::App* cmd = app.add_subcommand(name, description);
    cmd->add_option("FILE", file, "project file (.grasp.json)")->required();
    return cmd;
}

bool reportHasItsOwnFile(const std::string& report, const std::string& project, const std::string& output,
                         RunState& state)
{
    std::error_code ec;
    const auto same = [&ec](const std::string& a, const std::string& b) {
        return !a.empty() && !b.empty() &&
               std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
    };
    if (same(report, project) || same(report, output)) {
        std::cerr << "prehensile-cli: --report: " << report << " is also "
                  << (same(report, project) ? "the project read" : "the -o project")
                  << "; give the report a file of its own\n";
        state.exitCode = BadInput;
        return false;
    }
    return true;
}

bool standardOutputWritten(RunState& state, bool close)
{
    StandardOutput* out = state.standardOutput;
    const bool written = out == nullptr ? static_cast<bool>(std::cout.flush()) : (close ? out->close() : out->flush());
    if (written) {
        return true;
    }
    if (!state.standardOutputReported) {
        state.standardOutputReported = true;
        const std::string why = out == nullptr || out->error().empty() ? "a write failed" : out->error();
        std::cerr << "prehensile-cli: cannot write standard output: " << why << "\n";
    }
    state.exitCode = WriteFailed;
    return false;
}

std::string formatted(const char* format, ...)
{
    std::va_list args;
    va_start(args, format);
    std::va_list again;
    va_copy(again, args);
    const int size = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    std::string text(static_cast<std::size_t>(std::max(size, 0)), '\0');
    if (size > 0) {
        std::vsnprintf(text.data(), text.size() + 1, format, again);
    }
    va_end(again);
    return text;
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
                 "Exit status: 0 success, 1 degenerate grasp or failed check, 2 bad input, 3 an output "
                 "(a file or standard output) could not be written, 130 stopped by Ctrl-C."};
    app.name("prehensile-cli");
    app.require_subcommand(1);
    // Everything printed goes through one checked buffer; the close at the end is checked too.
    StandardOutput standardOutput;
    RunState state;
    state.standardOutput = &standardOutput;
    addAnalyzeCommand(app, state);
    addCheckCommand(app, state);
    addBalanceCommand(app, state);
    addCloseCommand(app, state);
    addActuateCommand(app, state);
    addSweepCommand(app, state);
    addModeEnergyCommand(app, state);
    addMarginCommand(app, state);
    addMapCommand(app, state);
    addOptimiseCommand(app, state);
    addBatchCommand(app, state);
    addNewCommand(app, state);
    addImportOutlineCommand(app, state);
    addPlanCommand(app, state);
    addExportCommand(app, state);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        state.exitCode = app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        state.exitCode = app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        state.exitCode = BadInput;
    }
    standardOutputWritten(state, true); // a failed write sets WriteFailed
    return state.exitCode;
}
