// Standard output is checked like a file: every command whose output cannot be written (a full
// disk, /dev/full) says so in words and exits 3 rather than 0.
#include "CliRunner.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using prehensile::test::CliRun;
using prehensile::test::runCli;

namespace {

std::string project(const std::string& name)
{
    return "\"" + std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name + "\"";
}

std::string temporary(const std::string& name)
{
    return (fs::temp_directory_path() / ("prehensile-stdout-" + std::to_string(::getpid()) + "-" + name)).string();
}

/// The project as one line of JSON Lines, count times.
std::string jsonLines(const std::string& name, int count)
{
    std::ifstream in(std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    std::string line;
    for (const char c : text) {
        if (c != '\n') {
            line += c;
        }
    }
    std::string lines;
    for (int k = 0; k < count; ++k) {
        lines += line + "\n";
    }
    return lines;
}

/// Every command that prints to standard output, with arguments that succeed.
std::vector<std::pair<std::string, std::string>> everyCommand(const std::string& jsonl, const std::string& out)
{
    const std::string paper = project("paper-example.grasp.json");
    const std::string kappa0 = "fingers[0].joints[1].contacts[0].kappa_o";
    const std::string kappa1 = "fingers[1].joints[1].contacts[0].kappa_o";
    std::string optimise = "optimise " + project("unstable-squeeze.grasp.json") + " --rebalance --evaluations 6";
    for (const char* c :
         {"fingers[0].joints[0]", "fingers[0].joints[1]", "fingers[1].joints[0]", "fingers[1].joints[1]"}) {
        optimise += std::string(" --param ") + c + ".contacts[0].normal_force 0.5 4";
    }
    return {
        {"analyze", "analyze " + paper},
        {"analyze json", "analyze " + paper + " --format json"},
        {"check", "check " + paper},
        {"balance", "balance " + paper + " -o \"" + out + "\""},
        {"close", "close " + paper + " -o \"" + out + "\""},
        {"sweep", "sweep " + paper + " --param " + kappa0 + " --from 0 --to 300 --steps 5"},
        {"map", "map " + paper + " --x " + kappa0 + " 50 150 3 --y " + kappa1 + " 100 200 2"},
        {"margin", "margin " + paper + " --directions 8"},
        {"mode-energy", "mode-energy " + paper + " --mode 1 --amplitude 0.1 --steps 5"},
        {"optimise", optimise},
        {"batch", "batch \"" + jsonl + "\" --no-sensitivities"},
        {"batch from standard input", "batch - --no-sensitivities < \"" + jsonl + "\""},
        {"export", "export " + paper + " --format svg -o \"" + out + ".svg\""},
        {"help", "--help"},
    };
}

} // namespace

TEST(CliStandardOutput, EveryCommandIntoDevFullExitsThreeSayingWhy)
{
    const std::string jsonl = temporary("projects.jsonl");
    std::ofstream(jsonl) << jsonLines("paper-example.grasp.json", 3);
    const std::string out = temporary("out.grasp.json");
    for (const auto& [name, args] : everyCommand(jsonl, out)) {
        SCOPED_TRACE(name);
        // Written to a file, the command succeeds and prints something...
        const CliRun ok = runCli(args);
        EXPECT_EQ(ok.status, 0) << ok.err;
        EXPECT_FALSE(ok.out.empty());
        // ... and to a device that takes nothing, it fails in words, exit 3.
        const CliRun full = runCli(args + " > /dev/full");
        EXPECT_EQ(full.status, 3) << full.err;
        EXPECT_NE(full.err.find("prehensile-cli: cannot write standard output: No space left on device\n"),
                  std::string::npos)
            << full.err;
        // batch does not claim its projects were analysed.
        EXPECT_EQ(full.err.find("analysed"), std::string::npos) << full.err;
    }
    fs::remove(jsonl);
    fs::remove(out);
}

TEST(CliStandardOutput, BatchIntoAFullDiskStopsAndDoesNotReportSuccess)
{
    // 400 projects (about 4 MB of results) into a file that may grow to 64 KiB (a file size
    // limit, SIGXFSZ ignored as a shell does with trap): exit 3 with the reason, no summary.
    const std::string jsonl = temporary("many.jsonl");
    std::ofstream(jsonl) << jsonLines("paper-example.grasp.json", 400);
    const std::string results = temporary("results.jsonl");
    const std::string command = "sh -c 'trap \"\" XFSZ; ulimit -f 128; exec \"" + std::string(PREHENSILE_CLI) +
                                "\" batch \"" + jsonl + "\" > \"" + results + "\"' 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string err;
    std::array<char, 4096> buffer{};
    for (std::size_t n = 0; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
        err.append(buffer.data(), n);
    }
    const int status = ::pclose(pipe);
    ASSERT_TRUE(WIFEXITED(status)) << err;
    EXPECT_EQ(WEXITSTATUS(status), 3) << err;
    EXPECT_EQ(err, "prehensile-cli: cannot write standard output: File too large\n");
    EXPECT_LE(fs::file_size(results), 128u * 1024u);
    fs::remove(jsonl);
    fs::remove(results);
}
