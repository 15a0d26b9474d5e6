// prehensile-cli plan as a user runs it: the best grasp written, the report of every candidate,
// exit 1 naming why when none is stable and valid, exit 2 for bad input naming the option.
#include "CliRunner.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

using Json = nlohmann::json;

namespace {

std::string project(const std::string& name)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name;
}

std::filesystem::path scratch(const std::string& name)
{
    return std::filesystem::temp_directory_path() / ("prehensile-plan-cli-" + std::to_string(::getpid()) + "-" + name);
}

Json readJson(const std::filesystem::path& p)
{
    std::ifstream in(p);
    return Json::parse(in);
}

} // namespace

TEST(CliPlan, WritesTheBestGraspAndReportsEveryCandidate)
{
    const auto out = scratch("best.grasp.json");
    const auto report = scratch("report.json");
    const prehensile::test::CliRun r =
        prehensile::test::runCli("plan " + project("paper-example.grasp.json") + " --candidates 60 --threads 2 -o " +
                                 out.string() + " --report " + report.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("unit-free lambda_min"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the best of 60 candidates"), std::string::npos) << r.out;
    const Json j = readJson(report);
    EXPECT_TRUE(j["ok"].get<bool>());
    EXPECT_TRUE(j["found"].get<bool>());
    EXPECT_EQ(j["objective"], "lambda_min");
    ASSERT_EQ(j["candidates"].size(), 60u);
    const Json& best = j["candidates"][j["ranking"][0].get<std::size_t>()];
    EXPECT_TRUE(best["feasible"].get<bool>());
    EXPECT_EQ(best["verdict"], "stable");
    for (const Json& c : j["candidates"]) {
        EXPECT_TRUE(c["pose"].contains("x") && c["pose"].contains("y") && c["pose"].contains("theta"));
        EXPECT_TRUE(c.contains("verdict") && c.contains("objective") && c.contains("violation"));
    }
    // The grasp written analyses as its candidate did: stable, layout valid.
    const prehensile::test::CliRun a = prehensile::test::runCli("analyze " + out.string() + " --format json");
    ASSERT_EQ(a.status, 0) << a.err;
    const Json analysis = Json::parse(a.out);
    EXPECT_EQ(analysis["verdict"], "stable");
    std::filesystem::remove(out);
    std::filesystem::remove(report);
}

TEST(CliPlan, ExitsOneNamingWhyWhenNoCandidateIsAStableValidGrasp)
{
    const auto out = scratch("none.grasp.json");
    // A box 60 mm and more above the paper's hand: no finger reaches.
    const prehensile::test::CliRun r = prehensile::test::runCli("plan " + project("paper-example.grasp.json") +
                                                                " --candidates 20 --y 0.06 0.07 -o " + out.string());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("no stable valid grasp in 20 candidates"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the best candidate: closing: fingers["), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not written"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliPlan, BadInputExitsTwoNamingTheOption)
{
    const auto out = scratch("bad.grasp.json");
    const prehensile::test::CliRun zero =
        prehensile::test::runCli("plan " + project("paper-example.grasp.json") + " --candidates 0 -o " + out.string());
    EXPECT_EQ(zero.status, 2);
    EXPECT_NE(zero.err.find("--candidates: expected 1 to 100000, got 0"), std::string::npos) << zero.err;
    const prehensile::test::CliRun bounds = prehensile::test::runCli("plan " + project("paper-example.grasp.json") +
                                                                     " --theta 0.5 -0.5 -o " + out.string());
    EXPECT_EQ(bounds.status, 2);
    EXPECT_NE(bounds.err.find("--theta: expected finite offsets, the lower not above the upper, got 0.5 and -0.5"),
              std::string::npos)
        << bounds.err;
    const prehensile::test::CliRun objective = prehensile::test::runCli("plan " + project("paper-example.grasp.json") +
                                                                        " --objective speed -o " + out.string());
    EXPECT_EQ(objective.status, 2);
    EXPECT_NE(objective.err.find("--objective"), std::string::npos) << objective.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}
