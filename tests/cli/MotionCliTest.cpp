// prehensile-cli sweep and mode-energy run as a user runs them: outputs parsed and checked
// against `prehensile-cli analyze`, exit codes, messages on stderr.

#include "CliRunner.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using CliResult = prehensile::test::CliRun;

CliResult cli(const std::string& args)
{
    return prehensile::test::runCli(args);
}

std::string paperExample()
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json";
}

std::string project(const std::string& name)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name;
}

/// A fresh path in the temp folder (nothing there yet).
std::string tempPath(const std::string& name)
{
    const fs::path file =
        fs::temp_directory_path() / ("prehensile-optimise-" + std::to_string(::getpid()) + "-" + name);
    fs::remove(file);
    return file.string();
}

Json readJson(const std::string& path)
{
    std::ifstream in(path);
    return Json::parse(in);
}

/// The paper example with kappa_o of fingers[0].joints[1].contacts[0] set, written to a temp file.
std::string paperExampleWithKappaO(double kappa, const std::string& tag)
{
    Json j = readJson(paperExample());
    j["fingers"][0]["joints"][1]["contacts"][0]["kappa_o"] = kappa;
    const fs::path file =
        fs::temp_directory_path() / ("prehensile-motion-" + tag + "-" + std::to_string(::getpid()) + ".grasp.json");
    std::ofstream(file) << j.dump(2);
    return file.string();
}

std::vector<std::vector<std::string>> csvRows(const std::string& text)
{
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream l(line);
        while (std::getline(l, cell, ',')) {
            cells.push_back(cell);
        }
        if (!line.empty() && line.back() == ',') {
            cells.emplace_back();
        }
        rows.push_back(cells);
    }
    return rows;
}

} // namespace

// Every sweep point's eigenvalues, verdict and wrench equal `analyze` of the project with that value.
TEST(CliSweep, JsonPointsEqualAnalyzeOfTheProjectWithTheValueSet)
{
    const std::string param = "fingers[0].joints[1].contacts[0].kappa_o";
    const CliResult r =
        cli("sweep \"" + paperExample() + "\" --param " + param + " --from 0 --to 300 --steps 4 --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["parameter"], param);
    EXPECT_EQ(j["unit"], "1/m");
    EXPECT_EQ(j["current_value"].get<double>(), 100.0);
    ASSERT_EQ(j["points"].size(), 4u);
    for (const Json& p : j["points"]) {
        const double value = p["value"].get<double>();
        const std::string file = paperExampleWithKappaO(value, "sweep");
        const CliResult a = cli("analyze \"" + file + "\" --format json --no-sensitivities");
        fs::remove(file);
        ASSERT_EQ(a.status, 0) << a.err;
        const Json aj = Json::parse(a.out);
        EXPECT_EQ(p["verdict"], aj["verdict"]) << value;
        for (int k = 0; k < 3; ++k) {
            // Both print the shortest text that reads back the same double.
            EXPECT_EQ(p["eigenvalues"][k].get<double>(), aj["eigenvalues"][k].get<double>()) << value;
            EXPECT_EQ(p["wrench"][k].get<double>(), aj["wrench"][k].get<double>()) << value;
        }
    }
    EXPECT_TRUE(j["zero_crossings"].is_array());
}

TEST(CliSweep, CsvHasOneRowPerValueWithTheEndsExact)
{
    const CliResult r =
        cli("sweep \"" + paperExample() + "\" --param fingers[1].joints[0].stiffness --from 5 --to 15 --steps 11");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = csvRows(r.out);
    ASSERT_EQ(rows.size(), 12u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"value", "verdict", "lambda_1", "lambda_2", "lambda_3", "G_x", "G_y",
                                                 "G_zeta"}));
    EXPECT_EQ(std::stod(rows[1][0]), 5.0);
    EXPECT_EQ(std::stod(rows[6][0]), 10.0);
    EXPECT_EQ(std::stod(rows[11][0]), 15.0);
    // The file's own value (s_a = 10) gives the paper's eigenvalues (docs/paper-notes.md).
    const Json a = Json::parse(cli("analyze \"" + paperExample() + "\" --format json").out);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(std::stod(rows[6][2 + static_cast<std::size_t>(k)]), a["eigenvalues"][k].get<double>());
    }
    EXPECT_EQ(rows[6][1], "stable");
}

TEST(CliSweep, BadPathExitsTwoNamingThePart)
{
    const CliResult r =
        cli("sweep \"" + paperExample() + "\" --param fingers[0].joints[7].q0 --from 0 --to 1 --steps 3");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("fingers[0].joints[7]: there are 2 joints"), std::string::npos) << r.err;
    EXPECT_EQ(cli("sweep \"" + paperExample() + "\" --param object.pose.x --from 0 --to 1 --steps 1").status, 2);
    EXPECT_EQ(
        cli("sweep \"" + paperExample() + "\" --param object.pose.x --from 0 --to 1 --steps 3 --format xml").status, 2);
    EXPECT_EQ(cli("sweep missing.grasp.json --param object.pose.x --from 0 --to 1 --steps 3").status, 2);
}

TEST(CliSweep, DegenerateAtEveryValueExitsOne)
{
    // kappa_o + kappa_f <= 0 at every value: no analysis anywhere.
    const CliResult r = cli("sweep \"" + paperExample() +
                            "\" --param fingers[0].joints[1].contacts[0].kappa_o --from -400 --to -300 --steps 3");
    EXPECT_EQ(r.status, 1);
    const auto rows = csvRows(r.out);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[1][1], "degenerate");
    EXPECT_EQ(rows[1][2], "");
    EXPECT_NE(r.err.find("degenerate at every value"), std::string::npos) << r.err;
}

// mode-energy: P = 1..3 picks the P-th entry of analyze's ascending eigenvalues; the curve's
// second difference at zero is lambda_P and the quadratic column is 1/2 lambda_P a^2.
TEST(CliModeEnergy, JsonCurveMatchesTheEigenvalueOfAnalyze)
{
    const Json a = Json::parse(cli("analyze \"" + paperExample() + "\" --format json").out);
    for (int mode = 1; mode <= 3; ++mode) {
        const CliResult r = cli("mode-energy \"" + paperExample() + "\" --mode " + std::to_string(mode) +
                                " --amplitude 0.0002 --steps 5 --format json");
        ASSERT_EQ(r.status, 0) << r.err;
        const Json j = Json::parse(r.out);
        const double lambda = a["eigenvalues"][mode - 1].get<double>();
        EXPECT_EQ(j["mode"], mode);
        EXPECT_EQ(j["eigenvalue"].get<double>(), lambda);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(j["eigenvector"][k].get<double>(), a["eigenvectors"][mode - 1][k].get<double>());
        }
        EXPECT_EQ(j["finger_motion"], "minimised");
        const Json& p = j["points"];
        ASSERT_EQ(p.size(), 5u);
        const double h = p[3]["amplitude"].get<double>();
        EXPECT_DOUBLE_EQ(h, 1e-4);
        const double second = (p[3]["energy"].get<double>() + p[1]["energy"].get<double>()) / (h * h);
        // Plain second difference: O(h^2 / L^2) ~ 1e-4 relative error.
        EXPECT_NEAR(second, lambda, 1e-3 * lambda) << mode;
        for (const Json& pt : p) {
            const double amp = pt["amplitude"].get<double>();
            EXPECT_DOUBLE_EQ(pt["quadratic"].get<double>(), 0.5 * lambda * amp * amp);
            EXPECT_LT(pt["relative_gradient"].get<double>(), 1e-10);
        }
    }
}

TEST(CliModeEnergy, CsvAndFirstOrder)
{
    const CliResult r =
        cli("mode-energy \"" + paperExample() + "\" --mode 1 --amplitude 0.1 --steps 101 --first-order");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = csvRows(r.out);
    ASSERT_EQ(rows.size(), 102u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"amplitude", "energy", "quadratic"}));
    EXPECT_EQ(std::stod(rows[1][0]), -0.1);
    EXPECT_EQ(std::stod(rows[51][0]), 0.0);
    EXPECT_EQ(std::stod(rows[51][1]), 0.0);
    EXPECT_EQ(std::stod(rows[101][0]), 0.1);
    const CliResult m = cli("mode-energy \"" + paperExample() + "\" --mode 1 --amplitude 0.1 --steps 101");
    ASSERT_EQ(m.status, 0) << m.err;
    const auto minimised = csvRows(m.out);
    for (std::size_t k = 1; k < rows.size(); ++k) {
        // The minimum over (alpha, beta) lies at or below the first-order fingers' energy.
        EXPECT_LE(std::stod(minimised[k][1]), std::stod(rows[k][1]) + 1e-18) << k;
    }
}

TEST(CliModeEnergy, BadArgumentsExitTwoDegenerateExitsOne)
{
    EXPECT_EQ(cli("mode-energy \"" + paperExample() + "\" --mode 0 --amplitude 0.1 --steps 5").status, 2);
    EXPECT_EQ(cli("mode-energy \"" + paperExample() + "\" --mode 4 --amplitude 0.1 --steps 5").status, 2);
    EXPECT_EQ(cli("mode-energy \"" + paperExample() + "\" --mode 1 --amplitude -1 --steps 5").status, 2);
    EXPECT_EQ(cli("mode-energy \"" + paperExample() + "\" --mode 1 --amplitude 0.1 --steps 1").status, 2);
    EXPECT_EQ(cli("mode-energy missing.grasp.json --mode 1 --amplitude 0.1 --steps 5").status, 2);
    for (const char* amplitude : {"nan", "inf"}) {
        const CliResult r =
            cli("mode-energy \"" + paperExample() + "\" --mode 1 --amplitude " + amplitude + " --steps 5");
        EXPECT_EQ(r.status, 2) << amplitude;
        EXPECT_NE(r.err.find("--amplitude"), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty());
    }
    const std::string degenerate = paperExampleWithKappaO(-300.0, "degenerate");
    const CliResult r = cli("mode-energy \"" + degenerate + "\" --mode 1 --amplitude 0.1 --steps 5");
    fs::remove(degenerate);
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("kappa_o"), std::string::npos) << r.err;
}

TEST(CliSweep, ARangeBeyondDoubleRangeIsBadInput)
{
    // The span of -1e308 .. 1e308 overflows to infinity: no NaN or inf rows, a message and exit 2.
    for (const std::string range : {"--from -1e308 --to 1e308", "--from nan --to 1", "--from 0 --to inf"}) {
        const CliResult r = cli("sweep \"" + paperExample() + "\" --param fingers[0].joints[0].contacts[0].kappa_o " +
                                range + " --steps 5");
        EXPECT_EQ(r.status, 2) << range;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_NE(r.err.find("--from/--to: expected finite numbers whose difference is finite"), std::string::npos)
            << r.err;
    }
}

TEST(CliSweep, JsonIsStreamedAndParses)
{
    // The streamed writer gives the same document shape as before: points and crossings.
    const CliResult r = cli("sweep \"" + paperExample() +
                            "\" --param fingers[0].joints[1].contacts[0].kappa_o --from 50 --to 400 --steps 41 "
                            "--format json");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["parameter"], "fingers[0].joints[1].contacts[0].kappa_o");
    EXPECT_EQ(j["points"].size(), 41u);
    EXPECT_DOUBLE_EQ(j["points"][40]["value"].get<double>(), 400.0);
    EXPECT_TRUE(j["zero_crossings"].is_array());
}

// prehensile-cli margin: the polar curve matches analyze's summary; --check reports the full
// energy's verdict; a grasp that is not stable has no margin.
TEST(CliMargin, CurveAgreesWithAnalyzeAndTheCheckReportsWhereTheModelsPart)
{
    const std::string file = std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example-under-gravity.grasp.json";
    const CliResult analysis = cli("analyze " + file + " --format json --no-sensitivities");
    ASSERT_EQ(analysis.status, 0) << analysis.err;
    const Json a = Json::parse(analysis.out);
    EXPECT_NEAR(a["load"]["wrench"][1].get<double>(), -0.05 * 9.81, 1e-15);
    ASSERT_TRUE(a["margin"]["available"].get<bool>());
    const double weakest = a["margin"]["weakest_force"]["margin"].get<double>();

    const CliResult csv = cli("margin " + file);
    ASSERT_EQ(csv.status, 0) << csv.err;
    const auto rows = csvRows(csv.out);
    ASSERT_EQ(rows.size(), 1u + 360u + 2u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"direction", "angle_deg", "margin", "unit", "first_contact"}));
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t r = 1; r <= 360; ++r) {
        EXPECT_EQ(rows[r][0], "force");
        EXPECT_NEAR(std::stod(rows[r][1]), static_cast<double>(r - 1), 1e-9);
        smallest = std::min(smallest, std::stod(rows[r][2]));
    }
    // The weakest is the first direction within the margin's tie tolerance (1e-12 relative) of
    // the smallest: the mirror-symmetric grasp has two whose margins differ by rounding only.
    EXPECT_GE(weakest, smallest);
    EXPECT_LE(weakest, smallest * (1.0 + 1e-12));
    EXPECT_EQ(rows[361][0], "moment_counter_clockwise");
    EXPECT_EQ(rows[361][3], "Nm");

    const CliResult checked = cli("margin " + file + " --format json --directions 36 --check");
    ASSERT_EQ(checked.status, 0) << checked.err;
    const Json m = Json::parse(checked.out);
    ASSERT_EQ(m["curve"].size(), 36u);
    ASSERT_EQ(m["check"].size(), 3u);
    const Json& first = m["check"][0];
    EXPECT_GT(first["points"][0]["relative_difference"].get<double>(), 0.0);
    EXPECT_LE(first["points"][0]["relative_difference"].get<double>(), 1e-3);
    EXPECT_FALSE(first["note"].get<std::string>().empty());

    const CliResult refused = cli("margin " + file + " --check");
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(refused.err.find("--check: needs --format json"), std::string::npos) << refused.err;

    const CliResult unstable =
        cli("margin " + std::string(PREHENSILE_SOURCE_DIR) + "/projects/unstable-squeeze.grasp.json");
    EXPECT_EQ(unstable.status, 1);
    EXPECT_NE(unstable.err.find("no load margin: the grasp is unstable"), std::string::npos) << unstable.err;
}

TEST(CliSweep, MeasuresAddForceClosureEpsilonAndTheMargins)
{
    const std::string file = std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json";
    const CliResult r = cli("sweep " + file +
                            " --param fingers[0].joints[1].contacts[0].kappa_o --from 0 --to 300 "
                            "--steps 4 --measures");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = csvRows(r.out);
    ASSERT_EQ(rows.size(), 5u);
    ASSERT_EQ(rows[0].size(), 13u);
    EXPECT_EQ(rows[0][8], "force_closed");
    EXPECT_EQ(rows[0][12], "margin_clockwise");
    // kappa_o = 100 1/m (the paper's, step 1) is stable: a margin; 300 1/m is not: none.
    EXPECT_EQ(rows[2][1], "stable");
    EXPECT_GT(std::stod(rows[2][10]), 0.0);
    EXPECT_EQ(rows[4][1], "unstable");
    EXPECT_EQ(rows[4].size() < 11 ? std::string() : rows[4][10], "");
    const CliResult json = cli("sweep " + file +
                               " --param object.mass --from 0 --to 0.1 --steps 3 --measures "
                               "--format json");
    ASSERT_EQ(json.status, 0) << json.err;
    const Json j = Json::parse(json.out);
    EXPECT_EQ(j["unit"], "kg");
    EXPECT_TRUE(j["points"][0]["margin_available"].get<bool>());
    // The shipped forces do not carry a weight: out of equilibrium, no margin.
    EXPECT_FALSE(j["points"][2]["margin_available"].get<bool>());
    EXPECT_TRUE(j["points"][2]["margin_weakest"].is_null());
}

TEST(CliMap, CsvAndJsonGiveTheAnalysisAtEveryPoint)
{
    // A 3 x 2 map of lambda_min over two distal kappa_o: one CSV row per point, x fastest; the
    // file's own values (100, 100) give analyze's lambda_1, and the JSON has the same numbers.
    const std::string x = "fingers[0].joints[1].contacts[0].kappa_o";
    const std::string y = "fingers[1].joints[1].contacts[0].kappa_o";
    const std::string args = " \"" + paperExample() + "\" --x " + x + " 50 150 3 --y " + y + " 100 200 2";
    const CliResult csv = cli("map" + args);
    ASSERT_EQ(csv.status, 0) << csv.err;
    const auto rows = csvRows(csv.out);
    ASSERT_EQ(rows.size(), 7u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"x", "y", "lambda_min", "verdict"}));
    EXPECT_EQ(std::stod(rows[2][0]), 100.0);
    EXPECT_EQ(std::stod(rows[2][1]), 100.0);
    const Json a = Json::parse(cli("analyze \"" + paperExample() + "\" --format json").out);
    EXPECT_EQ(std::stod(rows[2][2]), a["eigenvalues"][0].get<double>());
    EXPECT_EQ(rows[2][3], "stable");
    EXPECT_EQ(std::stod(rows[4][0]), 50.0);
    EXPECT_EQ(std::stod(rows[4][1]), 200.0);

    const CliResult json = cli("map" + args + " --format json --threads 1");
    ASSERT_EQ(json.status, 0) << json.err;
    const Json j = Json::parse(json.out);
    EXPECT_EQ(j["quantity"], "lambda_min");
    EXPECT_EQ(j["x"]["parameter"], x);
    EXPECT_EQ(j["x"]["current_value"].get<double>(), 100.0);
    ASSERT_EQ(j["values"].size(), 2u);
    ASSERT_EQ(j["values"][0].size(), 3u);
    EXPECT_EQ(j["values"][0][1].get<double>(), a["eigenvalues"][0].get<double>());
    EXPECT_EQ(j["verdicts"][0][1], "stable");
    EXPECT_TRUE(j["zero_contour"].is_array());
}

TEST(CliMap, BadAxesExitTwoNamingThem)
{
    const std::string y = " --y fingers[1].joints[1].contacts[0].kappa_o 0 1 3";
    const CliResult badPath = cli("map \"" + paperExample() + "\" --x fingers[9].base.x 0 1 3" + y);
    EXPECT_EQ(badPath.status, 2);
    EXPECT_NE(badPath.err.find("--x: fingers[9]"), std::string::npos) << badPath.err;
    const CliResult badSteps = cli("map \"" + paperExample() + "\" --x fingers[0].base.x 0 1 2.5" + y);
    EXPECT_EQ(badSteps.status, 2);
    EXPECT_NE(badSteps.err.find("--x: expected a whole number of steps from 2 to 1000, got 2.5"), std::string::npos)
        << badSteps.err;
    const CliResult badNumber = cli("map \"" + paperExample() + "\" --x fingers[0].base.x zero 1 3" + y);
    EXPECT_EQ(badNumber.status, 2);
    EXPECT_NE(badNumber.err.find("--x: expected PATH FROM TO STEPS"), std::string::npos) << badNumber.err;
}

TEST(CliOptimise, MakesTheUnstableSqueezeStableAndWritesIt)
{
    // The four normal forces of "squeezed too hard" between 0.5 and 4 N, re-balanced at every
    // step: the report starts unstable and ends stable and feasible, and the file written is
    // that design (analyze of it gives the report's end).
    std::string args = " \"" + project("unstable-squeeze.grasp.json") + "\" --rebalance";
    for (const char* c :
         {"fingers[0].joints[0]", "fingers[0].joints[1]", "fingers[1].joints[0]", "fingers[1].joints[1]"}) {
        args += std::string(" --param ") + c + ".contacts[0].normal_force 0.5 4";
    }
    const std::string out = tempPath("optimised.grasp.json");
    const CliResult r = cli("optimise" + args + " -o \"" + out + "\"");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["objective"], "lambda_min");
    EXPECT_EQ(j["start"]["verdict"], "unstable");
    EXPECT_EQ(j["end"]["verdict"], "stable");
    EXPECT_EQ(j["feasible"], true);
    EXPECT_EQ(j["applied"], true);
    EXPECT_EQ(j["evaluations"].size(), j["evaluations"].back()["index"].get<std::size_t>() + 1);
    const Json a = Json::parse(cli("analyze \"" + out + "\" --format json").out);
    EXPECT_EQ(a["verdict"], "stable");
    EXPECT_NE(r.err.find("raised from"), std::string::npos) << r.err;

    // Unreachable minimum force: exit 1, the report says why, and -o is not written.
    const std::string never = tempPath("never.grasp.json");
    const CliResult bad = cli("optimise" + args + " --min-force 5 -o \"" + never + "\"");
    EXPECT_EQ(bad.status, 1);
    EXPECT_EQ(Json::parse(bad.out)["feasible"], false);
    EXPECT_NE(bad.err.find("below the minimum 5 N"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(never));
}

TEST(CliOptimise, ARebalancedForceIsWrittenWithinItsBounds)
{
    // It reported feasible and wrote 3.628 N for bounds 3 to 3.5 N: the re-balance moved it.
    const std::string path = "fingers[0].joints[0].contacts[0].normal_force";
    const std::string out = tempPath("bounded.grasp.json");
    const CliResult r = cli("optimise \"" + project("unstable-squeeze.grasp.json") + "\" --rebalance --param " + path +
                            " 3 3.5 -o \"" + out + "\"");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["feasible"], true);
    const Json written = Json::parse(std::ifstream(out));
    const double force = written["fingers"][0]["joints"][0]["contacts"][0]["normal_force"].get<double>();
    EXPECT_GE(force, 3.0);
    EXPECT_LE(force, 3.5);
    const Json a = Json::parse(cli("analyze \"" + out + "\" --format json").out);
    EXPECT_NE(a["verdict"], "not in equilibrium");
}

TEST(CliOptimise, BadParametersExitTwoNamingThem)
{
    const std::string kf = "fingers[0].joints[0].contacts[0].kappa_f";
    const CliResult reversed = cli("optimise \"" + paperExample() + "\" --param " + kf + " 400 50");
    EXPECT_EQ(reversed.status, 2);
    EXPECT_NE(reversed.err.find(kf + ": expected a lower bound below the upper bound, got 400 and 50"),
              std::string::npos)
        << reversed.err;
    const CliResult word = cli("optimise \"" + paperExample() + "\" --param " + kf + " low 50");
    EXPECT_EQ(word.status, 2);
    EXPECT_NE(word.err.find("--param: expected PATH LOWER UPPER"), std::string::npos) << word.err;
    const CliResult force = cli("optimise \"" + paperExample() + "\" --param " + kf + " 50 400 --min-force -3");
    EXPECT_EQ(force.status, 2);
    EXPECT_NE(force.err.find("--min-force"), std::string::npos) << force.err;
    // 0 is given, not "unset": refused like any force that does not press.
    const CliResult zero = cli("optimise \"" + paperExample() + "\" --param " + kf + " 50 400 --min-force 0");
    EXPECT_EQ(zero.status, 2);
    EXPECT_NE(zero.err.find("--min-force: expected at least 1e-9 N"), std::string::npos) << zero.err;
    const CliResult rho = cli("optimise \"" + paperExample() + "\" --param " + kf + " 50 400 --rho 0");
    EXPECT_EQ(rho.status, 2);
    EXPECT_NE(rho.err.find("--rho: expected a length from 1e-9 to 1000 m, got 0"), std::string::npos) << rho.err;
    // Hexadecimal is not a value here; a subnormal number is one (and a bound like any other).
    const CliResult hex = cli("optimise \"" + paperExample() + "\" --param " + kf + " 0x10 400");
    EXPECT_EQ(hex.status, 2);
    EXPECT_NE(hex.err.find("--param: expected PATH LOWER UPPER"), std::string::npos) << hex.err;
    const CliResult tiny = cli("optimise \"" + paperExample() + "\" --param " + kf + " 5e-324 400");
    EXPECT_EQ(tiny.status, 0) << tiny.err;
    // The report never goes over the project it is about, or over the -o project.
    const std::string copy = tempPath("self.grasp.json");
    fs::copy_file(paperExample(), copy);
    const std::string before = readJson(copy).dump();
    const CliResult self = cli("optimise \"" + copy + "\" --param " + kf + " 50 400 --report \"" + copy + "\"");
    EXPECT_EQ(self.status, 2);
    EXPECT_NE(self.err.find("--report: "), std::string::npos) << self.err;
    EXPECT_EQ(readJson(copy).dump(), before);
    const CliResult both = cli("optimise \"" + paperExample() + "\" --param " + kf + " 50 400 --report \"" + copy +
                               "\" -o \"" + copy + "\"");
    EXPECT_EQ(both.status, 2);
    EXPECT_EQ(readJson(copy).dump(), before);
}
