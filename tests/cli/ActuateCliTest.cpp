// prehensile-cli actuate as a user runs it: closing the open tendon gripper, the ejection at a
// tension past the range that holds the tip example, bad options, and the JSON keys.

#include "CliRunner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::json;
using prehensile::test::CliRun;
using prehensile::test::runCli;

namespace {

std::string source(const std::string& relative)
{
    return (fs::path(PREHENSILE_SOURCE_DIR) / relative).string();
}

} // namespace

TEST(CliActuate, ClosesTheOpenGripperAndWritesIt)
{
    const fs::path out = fs::temp_directory_path() / "prehensile-cli-actuated.grasp.json";
    fs::remove(out);
    const CliRun r = runCli("actuate \"" + source("tests/data/actuate/tendon-gripper.open.grasp.json") + "\" -o \"" +
                            out.string() + "\"");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_NE(r.out.find("fingers[0].joints[0] closed 90 deg -> 98.9 deg, held from 1.55257 N by the touch of "
                         "fingers[0].joints[0]"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("4 contacts created where links touch"), std::string::npos);
    const CliRun a = runCli("analyze \"" + out.string() + "\" --format json --no-sensitivities --require-valid-layout");
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(Json::parse(a.out)["verdict"], "marginal");
    // The same as the shipped example, joint by joint.
    std::ifstream written(out);
    std::ifstream shipped(source("projects/tendon-gripper.grasp.json"));
    const Json w = Json::parse(written);
    const Json s = Json::parse(shipped);
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            EXPECT_EQ(w["fingers"][i]["joints"][j]["q0"], s["fingers"][i]["joints"][j]["q0"]);
        }
    }
}

TEST(CliActuate, ReportsTheEjectionAndStillWrites)
{
    const fs::path out = fs::temp_directory_path() / "prehensile-cli-ejected.grasp.json";
    fs::remove(out);
    const CliRun r = runCli("actuate \"" + source("projects/tendon-tip-ejection.grasp.json") +
                            "\" --tension 40 --format json -o \"" + out.string() + "\"");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("fingers[0].joints[0].contacts[0]: its computed normal force -2.50101 N is not positive: "
                         "the contact opens and link 1 (the proximal phalanx) leaves the object (ejection)"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(out));
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["closed"], true);
    EXPECT_EQ(j["joints"].size(), 4u);
    EXPECT_EQ(j["joints"][1]["cause"], "touch");
    EXPECT_EQ(j["joints"][1]["touching"], "fingers[0].joints[1]");
    EXPECT_NE(j["ejection"].get<std::string>().find("(ejection)"), std::string::npos);
    EXPECT_EQ(j["analysis"]["verdict"], "not in equilibrium");
}

TEST(CliActuate, RefusesBadOptionsWritingNothing)
{
    const fs::path out = fs::temp_directory_path() / "prehensile-cli-not-actuated.grasp.json";
    fs::remove(out);
    const std::string file = source("projects/tendon-gripper.grasp.json");
    CliRun r = runCli("actuate \"" + file + "\" --tension -1 -o \"" + out.string() + "\"");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--tension: expected a number >= 0 N, got -1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos);
    r = runCli("actuate \"" + file + "\" --tension 5 --tendon 3 -o \"" + out.string() + "\"");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--tendon: fingers[0] has 1 tendon(s), so there is no tendon 3"), std::string::npos) << r.err;
    r = runCli("actuate \"" + source("projects/paper-example.grasp.json") + "\" -o \"" + out.string() + "\"");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no finger is actuated"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}
