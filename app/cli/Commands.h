#pragma once

#include "model/Grasp.h"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace prehensile::cli {

/// Exit codes of prehensile-cli.
/// Exit codes of prehensile-cli (docs/cli.md). Interrupted: stopped by Ctrl-C (128 + SIGINT, as
/// a shell reports it).
enum ExitCode : int { Success = 0, Degenerate = 1, BadInput = 2, WriteFailed = 3, Interrupted = 130 };

class StandardOutput;

/// Shared state of one run: the exit code the chosen subcommand sets, and standard output.
struct RunState {
    int exitCode = Success;
    StandardOutput* standardOutput = nullptr;
    bool standardOutputReported = false;
};

/// Flushes standard output (std::cout, which main() points at a StandardOutput). True when every
/// byte printed so far was written; otherwise prints "prehensile-cli: cannot write standard
/// output: REASON" (once), sets WriteFailed and returns false. A command that goes on after
/// printing (batch, block by block) asks before it goes on and before it reports success; main()
/// asks for every command at the end, closing standard output.
bool standardOutputWritten(RunState& state, bool close = false);

/// printf's formatting into a string, for lines printed through std::cout.
[[gnu::format(printf, 1, 2)]] std::string formatted(const char* format, ...);

/// Loads a project for a command; on failure prints the error to stderr, sets BadInput and
/// returns nothing.
std::optional<Grasp> loadForCommand(const std::string& path, RunState& state);

/// The options of a command that writes a curve of one project, value by value (sweep,
/// mode-energy): FILE, the number of values and the output format.
struct CurveOptions {
    std::string file;
    int steps = 0;
    std::string format = "csv";
};

/// A subcommand `name` of `app` that reads one project: its first argument FILE, required, into
/// `file`.
CLI::App* addProjectCommand(CLI::App& app, const std::string& name, const std::string& description, std::string& file);

/// Whether --report names a file of its own: not the project read nor the -o project (two
/// outputs into one file, or the report over the project it is about). When not, prints why to
/// stderr and sets BadInput. An empty name is no file.
bool reportHasItsOwnFile(const std::string& report, const std::string& project, const std::string& output,
                         RunState& state);

/// True when an option's force is a finite number > 0; otherwise prints "OPTION: expected a
/// number > 0 N, got VALUE", sets BadInput and returns false.
bool requirePositiveForce(const char* option, double value, RunState& state);

/// The number a whole word spells (std::stod, every character used), or nothing.
std::optional<double> parseNumber(const std::string& word);

/// Each subcommand lives in its own file and registers itself here.
void addAnalyzeCommand(CLI::App& app, RunState& state);
void addCheckCommand(CLI::App& app, RunState& state);
void addBalanceCommand(CLI::App& app, RunState& state);
void addCloseCommand(CLI::App& app, RunState& state);
void addActuateCommand(CLI::App& app, RunState& state);
void addSweepCommand(CLI::App& app, RunState& state);
void addModeEnergyCommand(CLI::App& app, RunState& state);
void addMarginCommand(CLI::App& app, RunState& state);
void addMapCommand(CLI::App& app, RunState& state);
void addOptimiseCommand(CLI::App& app, RunState& state);
void addBatchCommand(CLI::App& app, RunState& state);
void addNewCommand(CLI::App& app, RunState& state);
void addImportOutlineCommand(CLI::App& app, RunState& state);
void addPlanCommand(CLI::App& app, RunState& state);
void addExportCommand(CLI::App& app, RunState& state);

} // namespace prehensile::cli
