// prehensile-cli run as a user runs it. Golden analyses live in tests/data/golden/; to renew
// them after an intended change: PREHENSILE_UPDATE_GOLDEN=1 build/release/tests/cli/prehensile-cli-tests

#include "CliRunner.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using prehensile::test::CliRun;
using prehensile::test::runCli;

std::string source(const std::string& rel)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/" + rel;
}

std::vector<fs::path> projects()
{
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(source("projects"))) {
        if (entry.path().string().ends_with(".grasp.json")) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

double largestNumber(const Json& value)
{
    if (value.is_number()) {
        return std::abs(value.get<double>());
    }
    double largest = 0.0;
    if (value.is_array()) {
        for (const Json& v : value) {
            largest = std::max(largest, largestNumber(v));
        }
    }
    return largest;
}

/// Compares two JSON values: numbers to a relative 1e-9 (of the larger of the two and of the
/// largest number in the enclosing array, nested arrays included), everything else exactly.
void expectClose(const Json& actual, const Json& expected, const std::string& where, double arrayScale = 0.0)
{
    if (expected.is_number()) {
        ASSERT_TRUE(actual.is_number()) << where;
        const double a = actual.get<double>();
        const double e = expected.get<double>();
        const double scale = std::max({std::abs(a), std::abs(e), arrayScale, 1e-300});
        EXPECT_LE(std::abs(a - e), 1e-9 * scale + 1e-15) << where << ": " << a << " vs golden " << e;
    } else if (expected.is_array()) {
        ASSERT_TRUE(actual.is_array()) << where;
        ASSERT_EQ(actual.size(), expected.size()) << where;
        // Round-off is relative to the whole quantity (a matrix, not one of its rows): a row of
        // structural zeros holds 1e-14 noise of the matrix's scale.
        const double scale = std::max(arrayScale, largestNumber(expected));
        for (std::size_t k = 0; k < expected.size(); ++k) {
            expectClose(actual[k], expected[k], where + "[" + std::to_string(k) + "]", scale);
        }
    } else if (expected.is_object()) {
        ASSERT_TRUE(actual.is_object()) << where;
        for (const auto& [key, value] : expected.items()) {
            ASSERT_TRUE(actual.contains(key)) << where << "." << key;
            if (key == "reason") {
                continue; // prose with round-off in it; the verdict is compared exactly
            }
            expectClose(actual[key], value, where + "." + key);
        }
        EXPECT_EQ(actual.size(), expected.size()) << where;
    } else {
        EXPECT_EQ(actual, expected) << where;
    }
}

} // namespace

TEST(CliAnalyze, EveryProjectMatchesItsGoldenAnalysis)
{
    const bool update = std::getenv("PREHENSILE_UPDATE_GOLDEN") != nullptr;
    const auto files = projects();
    ASSERT_GE(files.size(), 6u);
    for (const fs::path& file : files) {
        const CliRun r = runCli("analyze \"" + file.string() + "\" --format json");
        EXPECT_EQ(r.status, 0) << file << "\n" << r.err;
        EXPECT_TRUE(r.err.empty()) << r.err;
        const std::string name = file.filename().string();
        const fs::path golden = source("tests/data/golden/" + name.substr(0, name.size() - 11) + ".analysis.json");
        if (update) {
            std::ofstream(golden) << r.out;
            continue;
        }
        std::ifstream in(golden);
        ASSERT_TRUE(in.good()) << "no golden analysis " << golden;
        const Json expected = Json::parse(in);
        // The hints are prose, like the reason: CliAnalyze.HintsNameTheFix checks them.
        Json actual = Json::parse(r.out);
        if (!expected.contains("hints")) {
            actual.erase("hints");
        }
        expectClose(actual, expected, name);
    }
}

TEST(CliAnalyze, JsonHasTheDocumentedKeys)
{
    const CliRun r = runCli("analyze \"" + source("projects/paper-example.grasp.json") + "\" --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    ASSERT_EQ(j["wrench"].size(), 3u);
    ASSERT_EQ(j["stiffness"].size(), 3u);
    ASSERT_EQ(j["stiffness"][0].size(), 3u);
    ASSERT_EQ(j["eigenvalues"].size(), 3u);
    ASSERT_EQ(j["eigenvectors"].size(), 3u);
    EXPECT_TRUE(j["stable"].get<bool>());
    EXPECT_EQ(j["verdict"], "stable");
    // eq. (41) and Table 1
    EXPECT_NEAR(j["stiffness"][0][0].get<double>(), 620.704239, 1e-5);
    EXPECT_NEAR(j["stiffness"][1][1].get<double>(), 630.146174, 1e-5);
    EXPECT_NEAR(j["stiffness"][0][2].get<double>(), -0.0916309, 1e-7);
    EXPECT_NEAR(j["stiffness"][2][2].get<double>(), 0.0064461, 1e-7);
    const auto& l = j["eigenvalues"];
    EXPECT_LT(l[0].get<double>(), l[1].get<double>());
    EXPECT_LT(l[1].get<double>(), l[2].get<double>());
    EXPECT_NEAR(l[0].get<double>(), 0.0064325, 1e-7);
    // row p of eigenvectors belongs to eigenvalue p: mode 3 of Table 1 (rotation) comes first
    EXPECT_NEAR(std::abs(j["eigenvectors"][0][2].get<double>()), 1.0, 1e-6);
    EXPECT_NEAR(std::abs(j["eigenvectors"][2][1].get<double>()), 1.0, 1e-12);
    // 4 contacts x 5 parameters + 4 joints
    ASSERT_EQ(j["sensitivities"].size(), 24u);
    bool found = false;
    for (const Json& s : j["sensitivities"]) {
        ASSERT_EQ(s["direction"].size(), 3u);
        ASSERT_EQ(s["d_eigenvalues"].size(), 3u);
        if (s["parameter"] == "fingers[0].joints[1].contacts[0].kappa_o") {
            found = true;
            EXPECT_NEAR(s["direction"][0].get<double>(), 0.63, 0.005); // Table 2, b_o12
            EXPECT_NEAR(s["direction"][1].get<double>(), -0.65, 0.005);
        }
    }
    EXPECT_TRUE(found);
}

// The hints name the fix in the command line's words: the frictionless disc turns freely about its
// centre (the object origin: (0, 0) m, to 1e-12 m), the squeezed grasp names a parameter path, and a
// stable grasp has none (an empty array, so a script can always read the key).
TEST(CliAnalyze, HintsNameTheFix)
{
    const CliRun disc = runCli("analyze \"" + source("projects/three-finger-disc.grasp.json") + "\" --format json");
    ASSERT_EQ(disc.status, 0) << disc.err;
    const Json d = Json::parse(disc.out);
    ASSERT_EQ(d["verdict"], "marginal");
    ASSERT_EQ(d["hints"].size(), 1u) << d["hints"].dump();
    const Json& turn = d["hints"][0];
    EXPECT_EQ(turn["kind"], "concurrent-normals");
    EXPECT_NEAR(turn["point"][0].get<double>(), 0.0, 1e-12);
    EXPECT_NEAR(turn["point"][1].get<double>(), 0.0, 1e-12);
    EXPECT_NE(turn["text"].get<std::string>().find("contact_model"), std::string::npos) << turn["text"];

    const CliRun squeeze = runCli("analyze \"" + source("projects/unstable-squeeze.grasp.json") + "\" --format json");
    const Json u = Json::parse(squeeze.out);
    ASSERT_EQ(u["verdict"], "unstable");
    // The top of the ranking is the object's curvature; the second hint is the hand's own top.
    ASSERT_EQ(u["hints"].size(), 2u) << u["hints"].dump();
    EXPECT_EQ(u["hints"][0]["kind"], "move-parameter");
    EXPECT_EQ(u["hints"][1]["kind"], "move-parameter");
    EXPECT_EQ(u["hints"][0]["parameter"].get<std::string>().rfind("fingers[", 0), 0u) << u["hints"][0];
    EXPECT_EQ(std::abs(u["hints"][0]["direction"].get<int>()), 1);

    const CliRun text = runCli("analyze \"" + source("projects/three-finger-disc.grasp.json") + "\"");
    EXPECT_NE(text.out.find("\nhint: Every contact slides"), std::string::npos) << text.out;

    const CliRun paper = runCli("analyze \"" + source("projects/paper-example.grasp.json") + "\" --format json");
    EXPECT_TRUE(Json::parse(paper.out)["hints"].empty());
}

TEST(CliAnalyze, TextOutputShowsVerdictAndMatrix)
{
    const CliRun r = runCli("analyze \"" + source("projects/paper-example.grasp.json") + "\"");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("verdict: stable"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("620.7042"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("lambda_1 = "), std::string::npos);
}

TEST(CliAnalyze, TheBritishSpellingsAreAliases)
{
    // docs/cli.md, "Spelling": analyse is analyze, optimise is optimize, byte for byte.
    const std::string file = "\"" + source("projects/paper-example.grasp.json") + "\"";
    const CliRun analyze = runCli("analyze " + file + " --format json");
    const CliRun analyse = runCli("analyse " + file + " --format json");
    ASSERT_EQ(analyze.status, 0) << analyze.err;
    EXPECT_EQ(analyse.status, 0) << analyse.err;
    EXPECT_EQ(analyse.out, analyze.out);
    const std::string optimiseArgs =
        file + " --param fingers[0].joints[0].contacts[0].normal_force 0.5 2 --evaluations 20";
    const CliRun optimize = runCli("optimize " + optimiseArgs);
    const CliRun optimise = runCli("optimise " + optimiseArgs);
    EXPECT_EQ(optimize.status, optimise.status) << optimize.err;
    EXPECT_FALSE(optimize.out.empty()) << optimize.err;
    EXPECT_EQ(optimize.out, optimise.out);
    const CliRun help = runCli("--help");
    EXPECT_NE(help.out.find("optimize"), std::string::npos) << help.out;
}

TEST(CliAnalyze, BadFileExitsTwoWithTheFieldOnStderr)
{
    const fs::path bad = fs::temp_directory_path() / "prehensile-cli-bad.grasp.json";
    {
        std::ifstream in(source("projects/paper-example.grasp.json"));
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const auto at = text.find("\"stiffness\": 10");
        ASSERT_NE(at, std::string::npos);
        text.replace(at, 15, "\"stiffness\": -3");
        std::ofstream(bad) << text;
    }
    const CliRun r = runCli("analyze \"" + bad.string() + "\" --format json");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("fingers[0].joints[0].stiffness: expected a positive number, got -3"), std::string::npos)
        << r.err;
    fs::remove(bad);
    const CliRun missing = runCli("analyze /nonexistent/grasp.json");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("/nonexistent/grasp.json"), std::string::npos) << missing.err;
    EXPECT_EQ(runCli("analyze").status, 2);
    EXPECT_EQ(runCli("frobnicate").status, 2);
}

TEST(CliAnalyze, DegenerateGraspExitsOne)
{
    const fs::path bad = fs::temp_directory_path() / "prehensile-cli-degenerate.grasp.json";
    {
        std::ifstream in(source("projects/paper-example.grasp.json"));
        std::string text((std::istreambuf_iterator<char>(in)), {});
        // The first contact and the profile segment it lies on (its kappa_f follows the segment's).
        for (int k = 0; k < 2; ++k) {
            const auto at = text.find("\"kappa_f\": 200");
            ASSERT_NE(at, std::string::npos);
            text.replace(at, 14, "\"kappa_f\": -200");
        }
        std::ofstream(bad) << text;
    }
    const CliRun r = runCli("analyze \"" + bad.string() + "\" --format json");
    EXPECT_EQ(r.status, 1);
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["verdict"], "degenerate");
    EXPECT_FALSE(j.contains("stiffness")); // no numbers for a degenerate grasp
    EXPECT_NE(r.err.find("fingers[0].joints[0].contacts[0].kappa_o: kappa_o + kappa_f must be > 0"), std::string::npos)
        << r.err;
    fs::remove(bad);
}

namespace {

std::string readBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

} // namespace

TEST(CliBalance, AFullDiskLeavesTheFileItWouldReplace)
{
    // balance FILE -o FILE on a disk that fills up at 1 KiB (a file size limit, SIGXFSZ ignored
    // as a shell does with trap): the input keeps every byte, the message says why, exit 3.
    const fs::path file =
        fs::temp_directory_path() / ("prehensile-cli-full-" + std::to_string(::getpid()) + ".grasp.json");
    fs::copy_file(source("projects/paper-example.grasp.json"), file, fs::copy_options::overwrite_existing);
    const std::string before = readBytes(file);
    ASSERT_GT(before.size(), 2048u);
    const std::string command = "sh -c 'trap \"\" XFSZ; ulimit -f 2; exec \"" + std::string(PREHENSILE_CLI) +
                                "\" balance \"" + file.string() + "\" -o \"" + file.string() + "\"' 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
        out.append(buffer.data(), n);
    }
    const int status = ::pclose(pipe);
    ASSERT_TRUE(WIFEXITED(status)) << out;
    EXPECT_EQ(WEXITSTATUS(status), 3) << out;
    EXPECT_NE(out.find("prehensile-cli: cannot write " + file.string() + ": File too large"), std::string::npos) << out;
    EXPECT_EQ(readBytes(file), before);
    // No temporary file is left beside it.
    for (const auto& entry : fs::directory_iterator(file.parent_path())) {
        EXPECT_EQ(entry.path().filename().string().find("." + file.filename().string() + ".tmp-"), std::string::npos)
            << entry.path();
    }
    // Without the limit the same command balances the file in place, and it still loads.
    const CliRun ok = runCli("balance \"" + file.string() + "\" -o \"" + file.string() + "\"");
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_EQ(runCli("analyze \"" + file.string() + "\"").status, 0);
    fs::remove(file);
}

TEST(CliBalance, AMissingOutputFolderIsNamed)
{
    const CliRun r =
        runCli("balance \"" + source("projects/paper-example.grasp.json") + "\" -o /nonexistent-folder/x.json");
    EXPECT_EQ(r.status, 3);
    EXPECT_EQ(r.err, "prehensile-cli: cannot write /nonexistent-folder/x.json: the folder /nonexistent-folder does not "
                     "exist\n");
}

TEST(CliCheck, ALayoutTooLargeToCheckFails)
{
    // One link of 150 m (a length in mm written as m): the checks cannot run, and check says so
    // with a warning and exit 1 instead of passing.
    Json j = Json::parse(readBytes(source("projects/paper-example.grasp.json")));
    j["fingers"][0]["joints"][1]["length"] = 150.0;
    const fs::path file =
        fs::temp_directory_path() / ("prehensile-cli-150m-" + std::to_string(::getpid()) + ".grasp.json");
    std::ofstream(file) << j.dump(2);
    const CliRun r = runCli("check \"" + file.string() + "\"");
    fs::remove(file);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("is a length in mm written as m?"), std::string::npos) << r.out;
}

TEST(CliHostile, EveryHostileFileHasItsPinnedOutcome)
{
    // tests/data/hostile/: files the loader accepts or refuses at the edge of double precision,
    // of int pixels and of text encodings. analyze exits 0 with the verdict (1 when
    // degenerate), or 2 with the refusal naming the file; check fails where it cannot run.
    const Json outcomes = Json::parse(readBytes(source("tests/data/hostile/outcomes.json")))["files"];
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(source("tests/data/hostile"))) {
        const std::string name = entry.path().filename().string();
        if (!name.ends_with(".grasp.json")) {
            continue;
        }
        ++files;
        ASSERT_TRUE(outcomes.contains(name)) << name << " has no pinned outcome in outcomes.json";
        const Json& expected = outcomes[name];
        const CliRun r = runCli("analyze \"" + entry.path().string() + "\" --format json");
        if (expected.contains("refused")) {
            EXPECT_EQ(r.status, 2) << name;
            EXPECT_EQ(
                r.err.rfind("prehensile-cli: " + entry.path().string() + ": " + expected["refused"].get<std::string>(),
                            0),
                0u)
                << name << ": " << r.err;
            continue;
        }
        const std::string verdict = expected["verdict"];
        EXPECT_EQ(r.status, verdict == "degenerate" ? 1 : 0) << name << ": " << r.err;
        const Json j = Json::parse(r.out);
        EXPECT_EQ(j["verdict"], verdict) << name;
        if (expected.contains("reason")) {
            EXPECT_EQ(j["reason"].get<std::string>().rfind(expected["reason"].get<std::string>(), 0), 0u)
                << name << ": " << j["reason"];
        }
        if (verdict != "degenerate") {
            EXPECT_TRUE(j["stiffness"].is_array()) << name;
        }
        const CliRun check = runCli("check \"" + entry.path().string() + "\"");
        if (expected.value("check_fails", false)) {
            EXPECT_EQ(check.status, 1) << name << ": " << check.out;
        }
        EXPECT_NE(check.status, 2) << name << ": " << check.err;
    }
    EXPECT_EQ(files, outcomes.size());
}

namespace {

/// The paper example with one text replacement, written to a temporary file.
fs::path paperExampleWith(const std::string& name, const std::string& from, const std::string& to)
{
    std::ifstream in(source("projects/paper-example.grasp.json"));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const fs::path file = fs::temp_directory_path() / name;
    std::ofstream(file) << text;
    return file;
}

} // namespace

TEST(CliAnalyze, TheVerdictCountsTheLayout)
{
    // The paper example is valid; with its object frame 5 mm higher the contacts float off the
    // outline: still stable in numbers, but not a valid grasp, and --require-valid-layout fails.
    const CliRun valid = runCli("analyze \"" + source("projects/paper-example.grasp.json") +
                                "\" --format json --no-sensitivities --require-valid-layout");
    ASSERT_EQ(valid.status, 0) << valid.err;
    const Json v = Json::parse(valid.out);
    EXPECT_TRUE(v["grasp_valid"].get<bool>());
    EXPECT_EQ(v["layout"]["errors"], 0);
    EXPECT_EQ(v["layout"]["warnings"], 0);
    EXPECT_TRUE(v["layout"]["checked"].get<bool>());

    const fs::path moved = paperExampleWith("prehensile-cli-moved.grasp.json", "\"y\": 0.021213203435596427",
                                            "\"y\": 0.026213203435596427");
    const CliRun json = runCli("analyze \"" + moved.string() + "\" --format json --no-sensitivities");
    ASSERT_EQ(json.status, 0) << json.err; // without the flag the numbers are still reported
    const Json j = Json::parse(json.out);
    EXPECT_EQ(j["verdict"], "stable");
    EXPECT_FALSE(j["grasp_valid"].get<bool>());
    EXPECT_EQ(j["layout"]["errors"], 10); // 4 gaps, 4 normals, 2 distal links into the object
    const CliRun text = runCli("analyze \"" + moved.string() + "\" --no-sensitivities");
    EXPECT_EQ(text.out.rfind("grasp: ", 0), 0u);
    EXPECT_NE(text.out.find("LAYOUT INVALID: 10 errors, 0 warnings"), std::string::npos) << text.out;
    EXPECT_LT(text.out.find("LAYOUT INVALID"), text.out.find("verdict: stable")) << text.out;
    const CliRun strict = runCli("analyze \"" + moved.string() + "\" --require-valid-layout");
    EXPECT_EQ(strict.status, 1);
    EXPECT_NE(strict.err.find("layout invalid: 10 errors"), std::string::npos) << strict.err;
    fs::remove(moved);
}

TEST(CliClose, ClosesAnOpenedFingerAndWritesTheClosedProject)
{
    // The right finger's first joint opened by 20 degrees: close turns it back to 45 degrees.
    const fs::path opened = paperExampleWith("prehensile-cli-opened.grasp.json", "\"q0\": 0.7853981633974483",
                                             "\"q0\": 0.4363323129985824");
    const fs::path out = fs::temp_directory_path() / "prehensile-cli-closed.grasp.json";
    fs::remove(out);
    const CliRun r = runCli("close \"" + opened.string() + "\" -o \"" + out.string() + "\"");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("fingers[0].joints[0].q0 = 45 deg (+20 deg)"), std::string::npos) << r.out;
    const CliRun a = runCli("analyze \"" + out.string() + "\" --format json --no-sensitivities --require-valid-layout");
    ASSERT_EQ(a.status, 0) << a.err;
    const Json j = Json::parse(a.out);
    EXPECT_EQ(j["verdict"], "stable");
    EXPECT_NEAR(j["stiffness"][0][0].get<double>(), 620.704239, 1e-3);
    // --squeeze sets the total normal force: 8 N in the paper, 12 N asked.
    const CliRun squeezed = runCli("close \"" + opened.string() + "\" -o \"" + out.string() + "\" --squeeze 12");
    ASSERT_EQ(squeezed.status, 0) << squeezed.err;
    std::ifstream in(out);
    const Json project = Json::parse(in);
    double total = 0.0;
    for (const Json& f : project["fingers"]) {
        for (const Json& jt : f["joints"]) {
            for (const Json& c : jt["contacts"]) {
                total += c["normal_force"].get<double>();
            }
        }
    }
    EXPECT_NEAR(total, 12.0, 1e-9);
    fs::remove(opened);
    fs::remove(out);
}

TEST(CliClose, ATinySqueezeIsInEquilibriumOrRefused)
{
    // --squeeze 1e-12 exited 0 with a grasp that analyze called "not in equilibrium"; 1e-12 and
    // 1e-250 now balance, 1e-300 is refused naming the smallest squeeze, and nothing is written.
    const fs::path out = fs::temp_directory_path() / "prehensile-cli-tiny-squeeze.grasp.json";
    for (const char* squeeze : {"1e-12", "1e-250"}) {
        fs::remove(out);
        const CliRun r = runCli("close \"" + source("projects/paper-example.grasp.json") + "\" -o \"" + out.string() +
                                "\" --squeeze " + squeeze);
        ASSERT_EQ(r.status, 0) << squeeze << ": " << r.err;
        const CliRun a = runCli("analyze \"" + out.string() + "\" --format json --no-sensitivities");
        EXPECT_EQ(Json::parse(a.out)["verdict"], "stable") << squeeze;
    }
    fs::remove(out);
    const CliRun refused = runCli("close \"" + source("projects/paper-example.grasp.json") + "\" -o \"" + out.string() +
                                  "\" --squeeze 1e-300");
    EXPECT_EQ(refused.status, 1);
    EXPECT_NE(refused.err.find("squeeze at least 4e-280 N"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(CliClose, AFingerThatCannotReachWritesNothingAndExitsOne)
{
    const fs::path far = paperExampleWith("prehensile-cli-far.grasp.json", "\"x\": -0.01", "\"x\": -0.2");
    const fs::path out = fs::temp_directory_path() / "prehensile-cli-far-closed.grasp.json";
    fs::remove(out);
    const CliRun r = runCli("close \"" + far.string() + "\" -o \"" + out.string() + "\"");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("fingers[1] (left): cannot reach the object"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(runCli("close \"" + far.string() + "\" -o \"" + out.string() + "\" --squeeze -1").status, 2);
    fs::remove(far);
}

TEST(CliClose, SaysWhatStoppedEachJointInTextAndJson)
{
    // Written: each joint's q0 line is followed by what stopped it. Not written: the JSON on
    // standard output still gives every joint's stop, and standard error lists them after the problems.
    const fs::path opened = paperExampleWith("prehensile-cli-opened-json.grasp.json", "\"q0\": 0.7853981633974483",
                                             "\"q0\": 0.4363323129985824");
    const fs::path out = fs::temp_directory_path() / "prehensile-cli-closed-json.grasp.json";
    const CliRun text = runCli("close \"" + opened.string() + "\" -o \"" + out.string() + "\"");
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("  fingers[0].joints[0] stopped after 20 deg: "), std::string::npos) << text.out;
    const CliRun json = runCli("close \"" + opened.string() + "\" -o \"" + out.string() + "\" --format json");
    ASSERT_EQ(json.status, 0) << json.err;
    const Json j = Json::parse(json.out);
    EXPECT_EQ(j["closed"], true);
    ASSERT_EQ(j["joints"].size(), 4u);
    EXPECT_EQ(j["joints"][0]["path"], "fingers[0].joints[0]");
    EXPECT_EQ(j["joints"][0]["unit"], "rad");
    EXPECT_EQ(j["joints"][0]["stop"]["cause"], "object");
    EXPECT_EQ(j["joints"][0]["stop"]["touching"]["part"], "segment"); // the pad is a profile segment
    EXPECT_TRUE(j["joints"][0]["stop"]["touching"]["segment"].is_number_integer());
    EXPECT_LE(std::abs(j["joints"][0]["stop"]["gap"].get<double>()), 1e-7);

    const fs::path far = paperExampleWith("prehensile-cli-far-json.grasp.json", "\"x\": -0.01", "\"x\": -0.2");
    fs::remove(out);
    const CliRun refused = runCli("close \"" + far.string() + "\" -o \"" + out.string() + "\" --format json");
    EXPECT_EQ(refused.status, 1);
    EXPECT_FALSE(fs::exists(out));
    const Json r = Json::parse(refused.out);
    EXPECT_EQ(r["closed"], false);
    EXPECT_EQ(r["joints"][2]["stop"]["cause"], "nothing-in-range");
    EXPECT_GT(r["joints"][2]["stop"]["gap"].get<double>(), 0.1);
    const CliRun words = runCli("close \"" + far.string() + "\" -o \"" + out.string() + "\"");
    EXPECT_NE(words.err.find("what stopped each joint:\n  fingers[0].joints[0]"), std::string::npos) << words.err;
    EXPECT_NE(words.err.find("fingers[1].joints[0] did not move: nothing touches within 180 deg of turning"),
              std::string::npos)
        << words.err;
    fs::remove(opened);
    fs::remove(far);
    fs::remove(out);
}

TEST(CliAnalyze, AKappaThatFollowsTheOutlineIsTheOutlinesWithANote)
{
    // The first contact follows the outline (a stadium end, 100 1/m) but stores 90: the CLI
    // analyses 100, as the editor does, and says so on stderr; the output equals the example's.
    const fs::path stale = paperExampleWith("prehensile-cli-stale-kappa.grasp.json",
                                            "\"kappa_o\": 100.0,\n              \"kappa_o_from_outline\": false",
                                            "\"kappa_o\": 90.0,\n              \"kappa_o_from_outline\": true");
    const CliRun run = runCli("analyze \"" + stale.string() + "\" --format json --no-sensitivities");
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.err.find("note: fingers[0].joints[0].contacts[0].kappa_o: 90 1/m in the file"), std::string::npos)
        << run.err;
    const CliRun example =
        runCli("analyze \"" + source("projects/paper-example.grasp.json") + "\" --format json --no-sensitivities");
    ASSERT_EQ(example.status, 0) << example.err;
    EXPECT_TRUE(example.err.empty()) << example.err;
    const Json expected = Json::parse(example.out)["eigenvalues"];
    ASSERT_TRUE(expected.is_array() && expected.size() == 3u) << example.out;
    EXPECT_EQ(Json::parse(run.out)["eigenvalues"], expected);
    fs::remove(stale);
}
