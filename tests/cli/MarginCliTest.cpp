// The full model's load margin on the command line: analyze --nonlinear-margin puts it in the JSON
// (and a line in the text), margin --nonlinear gives both curves at the same directions.
#include "CliRunner.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

using Json = nlohmann::json;

namespace {

std::string project(const std::string& name)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name;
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

TEST(CliNonlinearMargin, AnalyzePutsTheFullModelsMarginInTheJson)
{
    const prehensile::test::CliRun plain =
        prehensile::test::runCli("analyze " + project("paper-example.grasp.json") + " --format json");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_FALSE(Json::parse(plain.out).contains("nonlinear_margin")); // only when asked for

    const prehensile::test::CliRun r = prehensile::test::runCli("analyze " + project("paper-example.grasp.json") +
                                                                " --format json --nonlinear-margin --no-sensitivities");
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    ASSERT_TRUE(j.contains("nonlinear_margin"));
    const Json& n = j["nonlinear_margin"];
    ASSERT_TRUE(n["available"].get<bool>());
    EXPECT_EQ(n["model"], "full energy");
    EXPECT_EQ(n["relative_tolerance"].get<double>(), 1e-3);
    EXPECT_EQ(n["directions"].get<int>(), 39);
    ASSERT_EQ(n["curve"].size(), 39u);
    // The paper example: 0.524 N at 300 deg, where it loses its stable equilibrium; the linear
    // model's own figure along that direction, and the linear weakest (2.37 N) in "margin".
    const Json& w = n["weakest_force"];
    EXPECT_NEAR(w["margin"].get<double>(), 0.524, 0.002);
    EXPECT_NEAR(w["angle"].get<double>() * 180.0 / 3.141592653589793, 300.0, 1e-9);
    EXPECT_EQ(w["end"], "loses stable equilibrium");
    EXPECT_TRUE(w["contact"].is_null());
    EXPECT_LE(w["ends_at"].get<double>() - w["margin"].get<double>(), 1e-3 * w["ends_at"].get<double>());
    EXPECT_GT(w["linear_margin"].get<double>(), w["margin"].get<double>());
    EXPECT_NEAR(j["margin"]["weakest_force"]["margin"].get<double>(), 2.375, 0.001);
    EXPECT_EQ(n["moment_counter_clockwise"]["end"], "loses stable equilibrium");
    // Directions a contact ends name it.
    bool named = false;
    for (const Json& d : n["curve"]) {
        if (d["end"] == "contact lets go") {
            named = named || d["contact"].get<std::string>().rfind("fingers[", 0) == 0;
        }
    }
    EXPECT_TRUE(named);

    const prehensile::test::CliRun text = prehensile::test::runCli(
        "analyze " + project("paper-example-under-gravity.grasp.json") + " --nonlinear-margin --no-sensitivities");
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("load margin (full model): weakest force 0.302 N (loses stable equilibrium) towards 310 "
                            "deg (base frame); linear model 1.49 N"),
              std::string::npos)
        << text.out;
}

TEST(CliNonlinearMargin, MarginGivesBothCurvesAtTheSameDirections)
{
    const prehensile::test::CliRun r =
        prehensile::test::runCli("margin " + project("paper-example.grasp.json") + " --directions 36 --nonlinear");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = csvRows(r.out);
    ASSERT_EQ(rows.size(), 1u + 36u + 2u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"direction", "angle_deg", "margin", "unit", "first_contact",
                                                 "full_margin", "full_ends_at", "full_end", "full_contact"}));
    for (std::size_t k = 1; k < rows.size(); ++k) {
        ASSERT_EQ(rows[k].size(), 9u) << k;
        const std::string& end = rows[k][7];
        EXPECT_TRUE(end == "loses stable equilibrium" || end == "contact lets go") << end;
        EXPECT_LE(std::stod(rows[k][5]), std::stod(rows[k][2]) * 1.001) << k; // never above the linear here
        EXPECT_EQ(rows[k][8].empty(), end != "contact lets go") << k;
    }
    EXPECT_NEAR(std::stod(rows[31][1]), 300.0, 1e-9);
    EXPECT_NEAR(std::stod(rows[31][5]), 0.524, 0.002);

    const prehensile::test::CliRun j = prehensile::test::runCli("margin " + project("paper-example.grasp.json") +
                                                                " --directions 8 --nonlinear --format json");
    ASSERT_EQ(j.status, 0) << j.err;
    const Json m = Json::parse(j.out);
    ASSERT_EQ(m["curve"].size(), 8u);
    ASSERT_EQ(m["nonlinear"]["curve"].size(), 8u); // the ring only, beside the linear curve
    for (std::size_t k = 0; k < 8; ++k) {
        EXPECT_EQ(m["curve"][k]["angle"], m["nonlinear"]["curve"][k]["angle"]);
    }

    const prehensile::test::CliRun unstable =
        prehensile::test::runCli("margin " + project("unstable-squeeze.grasp.json") + " --nonlinear");
    EXPECT_EQ(unstable.status, 1);
    EXPECT_NE(unstable.err.find("no load margin: the grasp is unstable"), std::string::npos) << unstable.err;
}
