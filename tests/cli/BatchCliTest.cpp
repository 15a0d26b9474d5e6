// prehensile-cli batch as a user runs it: memory bounded whatever the lines' lengths, standard
// input that is not a file, and the summary's counts.
#include "CliRunner.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using prehensile::test::CliRun;
using prehensile::test::runCli;

namespace {

std::string temporary(const std::string& name)
{
    return (fs::temp_directory_path() / ("prehensile-batch-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::string paperExampleLine(const std::string& from = "", const std::string& to = "")
{
    std::ifstream in(std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    // The first link's contact and the profile segment it lies on (which its kappa_f follows) both
    // take the change.
    for (int k = 0; k < 2 && !from.empty(); ++k) {
        text.replace(text.find(from), from.size(), to);
    }
    std::string line;
    for (const char c : text) {
        if (c != '\n') {
            line += c;
        }
    }
    return line;
}

struct BatchRun {
    int status = -1;
    long peakKiB = 0; ///< the largest resident set of the run
    std::string out;
    std::string err;
};

/// `prehensile-cli batch - --no-sensitivities --threads 2` fed `lines` lines, each `line` (with
/// its newline), through a pipe, under an address-space limit (a guard: a regression fails rather
/// than filling the machine); measures the run's peak resident set.
BatchRun feedBatch(const std::string& line, int lines, rlim_t addressSpace)
{
    const std::string outFile = temporary("out.jsonl");
    const std::string errFile = temporary("err.txt");
    int in[2];
    EXPECT_EQ(::pipe(in), 0);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(in[0], STDIN_FILENO);
        ::close(in[0]);
        ::close(in[1]);
        const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ::dup2(out, STDOUT_FILENO);
        ::dup2(err, STDERR_FILENO);
#ifdef __SANITIZE_ADDRESS__
        // AddressSanitizer reserves terabytes of address space for its shadow, so no limit on
        // it; freed memory goes back at once rather than into its quarantine, as without it.
        (void)addressSpace;
        const char* options = std::getenv("ASAN_OPTIONS");
        const std::string asan = std::string(options != nullptr ? options : "") + ":quarantine_size_mb=0";
        ::setenv("ASAN_OPTIONS", asan.c_str(), 1);
#else
        const rlimit limit{addressSpace, addressSpace};
        ::setrlimit(RLIMIT_AS, &limit);
#endif
        ::execl(PREHENSILE_CLI, PREHENSILE_CLI, "batch", "-", "--no-sensitivities", "--threads", "2",
                static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(in[0]);
    for (int k = 0; k < lines; ++k) {
        for (std::size_t at = 0; at < line.size();) {
            const ssize_t n = ::write(in[1], line.data() + at, line.size() - at);
            if (n <= 0) {
                break; // the reader died: the status says so
            }
            at += static_cast<std::size_t>(n);
        }
    }
    ::close(in[1]);
    BatchRun r;
    int status = 0;
    rusage usage{};
    ::wait4(pid, &status, 0, &usage);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.peakKiB = usage.ru_maxrss;
    std::ifstream o(outFile);
    r.out.assign(std::istreambuf_iterator<char>(o), {});
    std::ifstream e(errFile);
    r.err.assign(std::istreambuf_iterator<char>(e), {});
    fs::remove(outFile);
    fs::remove(errFile);
    return r;
}

/// What AddressSanitizer adds to a run's resident set, whatever the run holds: its shadow memory
/// and allocator caches (measured: 19 MB becomes 160 MB, 66 MB becomes 215 MB). Without it, none.
#ifdef __SANITIZE_ADDRESS__
constexpr long sanitizerKiB = 200 * 1000;
#else
constexpr long sanitizerKiB = 0;
#endif

int countLines(const std::string& text)
{
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

} // namespace

TEST(CliBatch, LinesOverTheProjectLimitAreNotHeld)
{
    // 60 lines of 5 MB, each longer than a project may be (4 MiB): refused by their length, and
    // none of them held. The run holds one line's first 4 MiB at a time (16-19 MB resident in
    // all, the program's own 12 MB with it), so 48 MB is a bound with room. It once held the
    // first 4 MiB of each until its block of 2048 lines was done (250 MB here, 1.2 GB for 300
    // such lines), and then each line's 4 MiB buffer until the block's byte budget (64 MiB) was
    // reached, as `text = std::string()` keeps a string's buffer (75-201 MB).
    ::signal(SIGPIPE, SIG_IGN);
    const std::string line = "{\"name\": \"" + std::string(5'000'000 - 13, 'x') + "\"}\n";
    const BatchRun r = feedBatch(line, 60, rlim_t{2} << 30);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(countLines(r.out), 60);
    EXPECT_NE(r.out.find("\"the line is 4999999 bytes, more than a project may be (4194304)\""), std::string::npos);
    EXPECT_EQ(r.err, "prehensile-cli: 60 projects: 0 analysed, 60 could not be read\n");
    EXPECT_LT(r.peakKiB, 48 * 1000 + sanitizerKiB) << "peak resident set " << r.peakKiB << " KiB";
}

TEST(CliBatch, ABlockOfLargeProjectsIsBoundedByItsBytes)
{
    // 60 lines just under the project limit (that do not parse) are projects to be read: a block
    // holds no more of them than its byte budget (64 MiB), not all 60 (240 MB) at once: 66 MB
    // resident here, so 120 MB leaves room for the allocator's rounding and still fails at two
    // blocks' worth.
    ::signal(SIGPIPE, SIG_IGN);
    const std::string line = "{\"name\" " + std::string(4'000'000, 'x') + "}\n";
    const BatchRun r = feedBatch(line, 60, rlim_t{2} << 30);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(countLines(r.out), 60);
    EXPECT_EQ(r.err, "prehensile-cli: 60 projects: 0 analysed, 60 could not be read\n");
    EXPECT_LT(r.peakKiB, 120 * 1000 + sanitizerKiB) << "peak resident set " << r.peakKiB << " KiB";
}

TEST(CliBatch, StandardInputThatIsAFolderIsAnError)
{
    // batch - < /tmp: reading a folder fails; it is not an empty file of no projects.
    const CliRun r = runCli("batch - < \"" + fs::temp_directory_path().string() + "\"");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "prehensile-cli: cannot read standard input: it is a folder\n");
    EXPECT_EQ(r.out, "");
    const CliRun named = runCli("batch \"" + fs::temp_directory_path().string() + "\"");
    EXPECT_EQ(named.status, 2);
    EXPECT_EQ(named.err,
              "prehensile-cli: cannot open \"" + fs::temp_directory_path().string() + "\": it is a folder\n");
}

TEST(CliBatch, TheSummaryCountsEveryProjectOnce)
{
    const std::string good = paperExampleLine();
    const std::string degenerate = paperExampleLine("\"kappa_f\": 200", "\"kappa_f\": -200");
    const std::string jsonl = temporary("summary.jsonl");
    const auto run = [&](const std::string& text) {
        std::ofstream(jsonl) << text;
        return runCli("batch \"" + jsonl + "\" --no-sensitivities");
    };
    EXPECT_EQ(run(good + "\n" + good + "\n").err, "prehensile-cli: 2 projects analysed\n");
    EXPECT_EQ(run(good + "\n").err, "prehensile-cli: 1 project analysed\n");
    const CliRun some = run(good + "\n{ not json\n" + degenerate + "\n" + good + "\n");
    EXPECT_EQ(some.status, 2);
    EXPECT_EQ(some.err, "prehensile-cli: 4 projects: 3 analysed (1 degenerate), 1 could not be read\n");
    const CliRun degenerateOnly = run(good + "\n" + degenerate + "\n");
    EXPECT_EQ(degenerateOnly.status, 1);
    EXPECT_EQ(degenerateOnly.err, "prehensile-cli: 2 projects: 2 analysed (1 degenerate)\n");
    fs::remove(jsonl);
}
