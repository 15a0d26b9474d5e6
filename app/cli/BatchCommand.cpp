// prehensile-cli batch: many projects in one process, one per line of a JSON Lines file.
#include "Commands.h"
#include "LineReader.h"

#include "design/WorkerThreads.h"
#include "io/AnalysisJson.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"
#include "mechanics/Analysis.h"

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace prehensile::cli {

namespace {

/// Lines read, analysed in parallel and written in order at a time: at most blockLines lines, and
/// no more than blockBytes of them held (a block of 2048 lines of 4 MiB would be 8 GiB), so memory
/// stays bounded whatever the file's length and the lines' lengths.
constexpr std::size_t blockLines = 2048;
constexpr std::size_t blockBytes = std::size_t{64} << 20;

struct Shard {
    long index = 1; ///< 1 to count
    long count = 1;
};

/// "I/N" with 1 <= I <= N, or nothing.
std::optional<Shard> parseShard(const std::string& word)
{
    const std::size_t slash = word.find('/');
    if (slash == std::string::npos) {
        return std::nullopt;
    }
    const std::optional<double> i = parseNumber(word.substr(0, slash));
    const std::optional<double> n = parseNumber(word.substr(slash + 1));
    if (!i || !n || *i != std::floor(*i) || *n != std::floor(*n) || !(*n >= 1 && *n <= 1e9) || !(*i >= 1 && *i <= *n)) {
        return std::nullopt;
    }
    return Shard{static_cast<long>(*i), static_cast<long>(*n)};
}

struct Line {
    std::size_t number = 0; ///< 1-based, in the whole file
    std::string text;       ///< the line; empty if it is longer than a project may be
    std::size_t bytes = 0;  ///< the line's whole length (without its newline)
    std::string out;
    int exitCode = Success;
};

/// The result line of one project line: its analysis as `analyze --format json` writes it,
/// compact, with "line" first; or the error, naming the field.
void analyseLine(Line& line, bool sensitivities)
{
    const std::string head = "{\"line\":" + std::to_string(line.number) + ",";
    const auto error = [&](const std::string& path, const std::string& message) {
        nlohmann::ordered_json e = {{"path", path}, {"message", message}};
        line.out = head + "\"error\":" + e.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "}\n";
    };
    if (line.bytes > maxProjectFileBytes) {
        error("", "the line is " + std::to_string(line.bytes) + " bytes, more than a project may be (" +
                      std::to_string(maxProjectFileBytes) + ")");
        line.exitCode = BadInput;
        return;
    }
    LoadResult r = parseProject(line.text);
    if (!r.ok()) {
        error(r.error.path, r.error.message);
        line.exitCode = BadInput;
        return;
    }
    AnalysisOptions options;
    options.sensitivities = sensitivities;
    const Analysis a = analyze(*r.grasp, options);
    const std::string json = analysisToJson(a, *r.grasp, -1);
    line.out = head + json.substr(1); // json is "{...}\n"
    line.exitCode = a.valid() ? Success : Degenerate;
}

/// "14 projects analysed", or "100000 projects: 89995 analysed (5 degenerate), 10000 could not be
/// read": every project counted once, the degenerate ones among those analysed.
std::string batchSummary(std::size_t projects, std::size_t failed, std::size_t degenerate)
{
    const auto count = [](std::size_t n, const char* word) {
        return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
    };
    if (failed == 0 && degenerate == 0) {
        return count(projects, "project") + " analysed";
    }
    std::string text = count(projects, "project") + ": " + std::to_string(projects - failed) + " analysed";
    if (degenerate > 0) {
        text += " (" + std::to_string(degenerate) + " degenerate)";
    }
    if (failed > 0) {
        text += ", " + std::to_string(failed) + " could not be read";
    }
    return text;
}

} // namespace

void addBatchCommand(CLI::App& app, RunState& state)
{
    struct Options {
        std::string input;
        std::string output;
        std::string shard = "1/1";
        int threads = 0;
        bool noSensitivities = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "batch", "Analyse many projects in one run: one project per line of a JSON Lines file (- for standard "
                 "input), one analysis per line out, in the order of the lines");
    cmd->add_option("IN", options->input, "JSON Lines file: a whole project on each line")->required();
    cmd->add_option("-o,--output", options->output, "write the results here (default: standard output)");
    cmd->add_option("--shard", options->shard,
                    "I/N: only lines I, I + N, I + 2N, ... (1 <= I <= N), to split a file between runs");
    cmd->add_option("--threads", options->threads, "worker threads (default: one per hardware thread)")
        ->check(CLI::Range(0, 256));
    cmd->add_flag("--no-sensitivities", options->noSensitivities, "skip the sensitivities");
    cmd->callback([options, &state]() {
        const std::optional<Shard> shard = parseShard(options->shard);
        if (!shard) {
            std::cerr << "prehensile-cli: --shard: expected I/N with whole numbers 1 <= I <= N, got " << options->shard
                      << "\n";
            state.exitCode = BadInput;
            return;
        }
        const bool fromStdin = options->input == "-";
        const std::string inputName = fromStdin ? "standard input" : "\"" + options->input + "\"";
        int fd = STDIN_FILENO;
        if (!fromStdin) {
            fd = ::open(options->input.c_str(), O_RDONLY | O_CLOEXEC);
            if (fd < 0) {
                std::cerr << "prehensile-cli: cannot open " << inputName << ": " << std::strerror(errno) << "\n";
                state.exitCode = BadInput;
                return;
            }
        }
        const std::unique_ptr<int, void (*)(int*)> closeInput(fromStdin ? nullptr : &fd, [](int* f) { ::close(*f); });
        // A folder (given by name, or as standard input: batch - < /tmp) holds no lines: reading it
        // fails, and it must not pass for an empty file.
        if (struct stat st{}; ::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
            std::cerr << "prehensile-cli: cannot " << (fromStdin ? "read " : "open ") << inputName
                      << ": it is a folder\n";
            state.exitCode = BadInput;
            return;
        }
        if (!fromStdin && !options->output.empty()) {
            std::error_code ec;
            if (std::filesystem::equivalent(options->input, options->output, ec)) {
                std::cerr << "prehensile-cli: -o: " << options->output
                          << " is the input file; the results would overwrite the projects\n";
                state.exitCode = BadInput;
                return;
            }
        }
        SafeFileStream out;
        const bool toStdout = options->output.empty();
        if (!toStdout) {
            if (const SafeWriteResult opened = out.open(options->output); !opened.ok()) {
                std::cerr << "prehensile-cli: " << opened.error << "\n";
                state.exitCode = WriteFailed;
                return;
            }
        }
        const int threads = options->threads > 0 ? options->threads
                                                 : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
        std::size_t number = 0;
        std::size_t projects = 0;
        std::size_t failed = 0;
        std::size_t degenerate = 0;
        std::vector<Line> block;
        std::size_t held = 0; // bytes of the block's lines
        // Analyses the block and writes its results in order; false once a write has failed.
        const auto flush = [&]() -> bool {
            std::atomic<std::size_t> next{0};
            const auto work = [&]() {
                for (std::size_t k = next.fetch_add(1); k < block.size(); k = next.fetch_add(1)) {
                    analyseLine(block[k], !options->noSensitivities);
                    std::string().swap(block[k].text); // the project is done with: its storage goes
                }
            };
            runOnThreads(threads, block.size(), work);
            for (const Line& line : block) {
                ++projects;
                failed += line.exitCode == BadInput ? 1 : 0;
                degenerate += line.exitCode == Degenerate ? 1 : 0;
                if (toStdout) {
                    std::cout << line.out;
                } else if (!out.write(line.out)) {
                    return false;
                }
            }
            block.clear();
            held = 0;
            return toStdout ? standardOutputWritten(state) : true;
        };
        LineReader reader(fd, maxProjectFileBytes);
        std::string text;
        std::size_t bytes = 0;
        bool writing = true;
        while (writing && reader.next(text, bytes)) {
            ++number;
            if (static_cast<long>((number - 1) % static_cast<std::size_t>(shard->count)) != shard->index - 1) {
                continue;
            }
            if (bytes <= maxProjectFileBytes && text.find_first_not_of(" \t\r") == std::string::npos) {
                continue; // a blank line is no project
            }
            held += text.capacity();
            block.push_back({number, std::move(text), bytes, {}, Success});
            std::string().swap(text);
            if (block.size() == blockLines || held >= blockBytes) {
                writing = flush();
            }
        }
        if (!reader.error().empty()) {
            std::cerr << "prehensile-cli: cannot read " << inputName << ": " << reader.error() << "\n";
            state.exitCode = BadInput;
            return; // the stream's destructor removes the half-written temporary file
        }
        if (writing) {
            writing = flush(); // a failed write shows in out.error(), or in standard output's check
        }
        if (toStdout && !writing) {
            return; // the reason is on stderr, the exit status 3
        }
        if (!toStdout) {
            const SafeWriteResult committed = out.error().empty() ? out.commit() : SafeWriteResult{out.error()};
            if (!committed.ok()) {
                std::cerr << "prehensile-cli: " << committed.error << "\n";
                state.exitCode = WriteFailed;
                return;
            }
        }
        std::cerr << "prehensile-cli: " << batchSummary(projects, failed, degenerate);
        if (shard->count > 1) {
            std::cerr << " (shard " << shard->index << "/" << shard->count << " of " << number << " lines)";
        }
        std::cerr << "\n";
        state.exitCode = failed > 0 ? BadInput : degenerate > 0 ? Degenerate : Success;
    });
}

} // namespace prehensile::cli
