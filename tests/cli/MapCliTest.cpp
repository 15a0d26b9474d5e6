// prehensile-cli map over a slow grasp: progress and an estimate on stderr, Ctrl-C stops it
// cleanly; a point whose re-balance fails says so.
#include "CliRunner.h"
#include "LimitGrasp.h"

#include "io/ProjectFile.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <poll.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using Json = nlohmann::json;
using prehensile::test::CliRun;
using prehensile::test::runCli;

namespace {

std::string temporary(const std::string& name)
{
    return (fs::temp_directory_path() / ("prehensile-map-" + std::to_string(::getpid()) + "-" + name)).string();
}

} // namespace

TEST(CliMap, ASlowMapReportsProgressAndCtrlCStopsItWritingNothing)
{
    // A 100 x 100 map of the grasp at every file limit (1,408 contacts) runs for several seconds
    // (a few milliseconds a point; with --reclose about a second). Its progress comes on stderr
    // after a second, with an estimate of the time left; a Ctrl-C then stops the workers after
    // the point each is on, writes nothing to standard output and exits 130.
    const std::string file = temporary("limit.grasp.json");
    ASSERT_TRUE(prehensile::saveProjectFile(file, prehensile::test::limitGrasp()).ok());
    const std::string outFile = temporary("map.csv");
    int err[2];
    ASSERT_EQ(::pipe(err), 0);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(err[1], STDERR_FILENO);
        ::close(err[0]);
        ::close(err[1]);
        const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ::dup2(out, STDOUT_FILENO);
        ::execl(PREHENSILE_CLI, PREHENSILE_CLI, "map", file.c_str(), "--x", "fingers[0].base.x", "0.11", "0.13", "100",
                "--y", "fingers[1].base.x", "0.11", "0.13", "100", "--threads", "2", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(err[1]);
    std::string text;
    bool interrupted = false;
    const auto read = [&](int timeoutMs) {
        pollfd p{err[0], POLLIN, 0};
        if (::poll(&p, 1, timeoutMs) <= 0) {
            return true;
        }
        char buffer[4096];
        const ssize_t n = ::read(err[0], buffer, sizeof buffer);
        if (n <= 0) {
            return false;
        }
        text.append(buffer, static_cast<std::size_t>(n));
        return true;
    };
    // Wait for a line with an estimate (at most 20 s), then press Ctrl-C.
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(20) && read(100)) {
        if (text.find(" left (Ctrl-C stops)\n") != std::string::npos) {
            ::kill(pid, SIGINT);
            interrupted = true;
            break;
        }
    }
    const auto pressed = std::chrono::steady_clock::now();
    if (!interrupted) {
        ::kill(pid, SIGKILL);
    }
    while (read(1000)) {
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    const double stopping = std::chrono::duration<double>(std::chrono::steady_clock::now() - pressed).count();
    ::close(err[0]);
    ASSERT_TRUE(interrupted) << text;
    EXPECT_NE(text.find(" of 10000 points ("), std::string::npos) << text;
    EXPECT_NE(text.find(" %), about "), std::string::npos) << text;
    ASSERT_TRUE(WIFEXITED(status)) << text;
    EXPECT_EQ(WEXITSTATUS(status), 130) << text;
    EXPECT_NE(text.find("prehensile-cli: map: stopped by Ctrl-C after "), std::string::npos) << text;
    EXPECT_NE(text.find(" of 10000 points; nothing written\n"), std::string::npos) << text;
    EXPECT_LT(stopping, 5.0); // the workers stop after their current point
    EXPECT_EQ(fs::file_size(outFile), 0u);
    fs::remove(outFile);
    fs::remove(file);
}

TEST(CliMap, AGridBeyondTheCapIsRefusedInWords)
{
    const std::string paper = std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json";
    const CliRun r = runCli("map \"" + paper + "\" --x fingers[0].base.x 0 1 1001 --y fingers[1].base.x 0 1 3");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "prehensile-cli: --x: expected a whole number of steps from 2 to 1000, got 1001\n");
}

TEST(CliMap, APointWhoseReBalanceFailsSaysSoNotDegenerate)
{
    // The distal normals of the paper example tilted far apart: at some points no normal forces
    // balance, and those points say "re-balance failed" (they are not degenerate grasps: they
    // were never analysed); where every point fails, the message says so.
    const std::string paper = "\"" + std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json\"";
    const std::string x = " --x fingers[0].joints[1].contacts[0].normal_tilt ";
    const std::string y = " --y fingers[1].joints[1].contacts[0].normal_tilt ";
    const CliRun some = runCli("map " + paper + x + "-1.5 1.5 4" + y + "-1.5 1.5 3 --rebalance");
    EXPECT_EQ(some.status, 0) << some.err;
    EXPECT_NE(some.out.find("\n-1.5,-1.5,,re-balance failed\n"), std::string::npos) << some.out;
    EXPECT_NE(some.out.find("\n0.5,0,0.0835818"), std::string::npos) << some.out;
    EXPECT_EQ(some.out.find("degenerate"), std::string::npos) << some.out;

    const CliRun none = runCli("map " + paper + x + "-1.5 -1.2 2" + y + "1.2 1.5 2 --rebalance --format json");
    EXPECT_EQ(none.status, 1);
    EXPECT_EQ(none.err, "prehensile-cli: " + paper.substr(1, paper.size() - 2) +
                            ": no point of the map has an analysis: re-balance failed at 4 of 4 points\n");
    const Json j = Json::parse(none.out);
    EXPECT_EQ(j["verdicts"][0][0], "re-balance failed");
    EXPECT_TRUE(j["values"][1][1].is_null());
}
