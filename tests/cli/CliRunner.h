#pragma once

// Runs prehensile-cli as a user does: a shell command, stdout and stderr captured apart.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace prehensile::test {

struct CliRun {
    int status = -1; ///< exit status, -1 if the process did not exit normally
    std::string out;
    std::string err;
};

/// `prehensile-cli ARGS` (ARGS as a shell would split them).
inline CliRun runCli(const std::string& args)
{
    namespace fs = std::filesystem;
    static int calls = 0;
    const fs::path errFile = fs::temp_directory_path() / ("prehensile-cli-test-" + std::to_string(::getpid()) + "-" +
                                                          std::to_string(++calls) + ".err");
    const std::string command = std::string("\"") + PREHENSILE_CLI + "\" " + args + " 2>\"" + errFile.string() + "\"";
    CliRun r;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return r;
    }
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
        r.out.append(buffer.data(), n);
    }
    const int status = ::pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream e(errFile);
    r.err.assign(std::istreambuf_iterator<char>(e), {});
    fs::remove(errFile);
    return r;
}

} // namespace prehensile::test
