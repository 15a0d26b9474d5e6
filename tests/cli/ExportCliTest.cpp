// prehensile-cli export as a user runs it: both formats written through the safe write, bad input
// and unwritable places refused with the old file kept.

#include "CliRunner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using prehensile::test::runCli;

namespace {

std::string example(const char* name)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/projects/" + name;
}

std::string scratch(const std::string& name)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "prehensile-export-cli-test";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

std::string contents(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST(ExportCli, WritesAnSvgDrawingAndAMujocoModel)
{
    const std::string svg = scratch("paper.svg");
    auto r = runCli("export " + example("paper-example.grasp.json") + " --format svg -o " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string drawing = contents(svg);
    EXPECT_NE(drawing.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
    EXPECT_NE(drawing.find("verdict: stable"), std::string::npos);
    r = runCli("export " + example("paper-example.grasp.json") + " --format svg --no-legend -o " + svg);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(contents(svg).find("<text"), std::string::npos);

    const std::string xml = scratch("paper.xml");
    r = runCli("export " + example("paper-example.grasp.json") + " --format mjcf -o " + xml);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string model = contents(xml);
    EXPECT_NE(model.find("<mujoco model=\"Paper example (Section 6)\">"), std::string::npos);
    EXPECT_NE(model.find("<joint name=\"fingers[0].joints[0]\" type=\"hinge\""), std::string::npos);
    EXPECT_NE(model.find("<pair name=\"fingers[1].joints[1].contacts[0]\""), std::string::npos);
    // A concave pad is exported flat, and the command says so.
    r = runCli("export " + example("concave-pads.grasp.json") + " --format mjcf -o " + xml);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("fingers[0].joints[1].contacts[0]: a concave pad (kappa_f < 0) is exported flat"),
              std::string::npos)
        << r.err;
}

TEST(ExportCli, BadInputAndUnwritablePlacesExitWithAMessageAndWriteNothing)
{
    const std::string out = scratch("kept.svg");
    {
        std::ofstream(out) << "old";
    }
    auto r = runCli("export " + example("paper-example.grasp.json") + " --format dxf -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
    r = runCli("export " + scratch("missing.grasp.json") + " --format svg -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("missing.grasp.json"), std::string::npos) << r.err;
    r = runCli("export " + example("paper-example.grasp.json") + " --format mjcf -o " + scratch("no/folder/x.xml"));
    EXPECT_EQ(r.status, 3);
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    EXPECT_EQ(contents(out), "old");
}
