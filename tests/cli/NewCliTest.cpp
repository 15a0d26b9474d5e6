// prehensile-cli new: the three grasps of issue 32's acceptance from the command line, each
// written, then analysed by `analyze` as a user would: exit 0, grasp_valid true, verdict stable.
#include "CliRunner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using prehensile::test::runCli;

namespace {

std::string tempPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() /
            ("prehensile-new-" + std::to_string(::getpid()) + "-" + name + ".grasp.json"))
        .string();
}

/// Runs `new ARGS -o OUT`, then `analyze OUT --format json`, and checks the grasp is stable and valid.
void expectStableValid(const std::string& args, const std::string& name)
{
    const std::string out = tempPath(name);
    const auto made = runCli("new " + args + " -o " + out);
    ASSERT_EQ(made.status, 0) << made.err;
    EXPECT_NE(made.out.find("stable, layout valid"), std::string::npos) << made.out;
    const auto analysed = runCli("analyze " + out + " --format json --no-sensitivities");
    ASSERT_EQ(analysed.status, 0) << analysed.err;
    const nlohmann::json j = nlohmann::json::parse(analysed.out);
    EXPECT_EQ(j.at("verdict"), "stable");
    EXPECT_EQ(j.at("grasp_valid"), true);
    const auto checked = runCli("check " + out);
    EXPECT_EQ(checked.status, 0) << checked.out;
    std::filesystem::remove(out);
}

} // namespace

TEST(NewCli, ThreeFingersRoundADiscOfRadius30mmWithRollingContacts)
{
    expectStableValid("--fingers 3 --phalanges 3 --object disc:0.03 --contact-model rolling --friction 0.5", "disc");
}

TEST(NewCli, TwoFingersOfTwoPhalangesRoundAnEllipse40By25mmFrictionless)
{
    expectStableValid("--fingers 2 --phalanges 2 --object ellipse:0.02,0.0125", "ellipse");
}

TEST(NewCli, ThreeFingersRoundA50mmSquareWith5mmFillets)
{
    expectStableValid("--fingers 3 --phalanges 2 --object rounded-square:0.05,0.005", "square");
}

TEST(NewCli, AFrictionlessDiscExitsOneSayingWhyAndWritesNothing)
{
    const std::string out = tempPath("frictionless");
    const auto r = runCli("new --fingers 3 --phalanges 3 --object disc:0.03 -o " + out);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cannot resist turning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("rolling or sticking contacts with friction"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(NewCli, BadArgumentsExitTwoNamingTheOptionAndValue)
{
    const std::string out = tempPath("bad");
    auto r = runCli("new --fingers 3 --phalanges 2 --object cube:0.03 -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--object: expected disc:R, ellipse:A,B, stadium:R,L or rounded-square:S,R (sizes in m), "
                         "got \"cube:0.03\""),
              std::string::npos)
        << r.err;
    r = runCli("new --fingers 3 --phalanges 2 --object ellipse:0.02 -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--object: expected 2 sizes"), std::string::npos) << r.err;
    r = runCli("new --fingers 1 --phalanges 2 --object disc:0.03 -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("fingers: expected 2 to 8, got 1"), std::string::npos) << r.err;
    r = runCli("new --fingers 3 --phalanges 2 --link-lengths 0.02,abc --object disc:0.03 -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--link-lengths: expected numbers in m, comma-separated, got \"0.02,abc\""), std::string::npos)
        << r.err;
    r = runCli("new --fingers 3 --phalanges 2 --object disc:0.03 --squeeze -1 -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("squeeze: expected a number > 0 N, got -1"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}
