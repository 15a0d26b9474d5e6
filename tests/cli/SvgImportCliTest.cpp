// prehensile-cli import-outline with SVG drawings, as a user runs it: the paper example's own
// stadium, a shape picked by its id, and every hostile drawing refused without writing.
#include "CliRunner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using prehensile::test::runCli;

namespace {

std::string source(const std::string& relative)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/" + relative;
}

std::string tempPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() /
            ("prehensile-svg-import-" + std::to_string(::getpid()) + "-" + name + ".grasp.json"))
        .string();
}

std::string readWholeFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

// The stadium as an SVG path: four segments (two lines, two half-turn arcs), the fingers kept,
// the layout reported (the stadium is the paper example's own: no new finding, exit 0).
TEST(SvgImportCli, WritesTheStadiumPath)
{
    const std::string out = tempPath("stadium");
    const auto r = runCli("import-outline " + source("tests/data/import/paper-example-stadium.svg") + " --into " +
                          source("projects/paper-example.grasp.json") + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream in(out);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("object").at("outline").at("kind"), "path");
    EXPECT_EQ(j.at("object").at("outline").at("segments").size(), 4u);
    EXPECT_EQ(j.at("fingers").size(), 2u);
    std::filesystem::remove(out);
}

// --element by an SVG id; the same drawing without it lists the shapes by id and index; a drawing
// named neither .svg nor .dxf is read by its start.
TEST(SvgImportCli, PicksByIdAndReadsByContent)
{
    const std::string out = tempPath("circle");
    const std::string into = " --into " + source("projects/paper-example.grasp.json") + " -o " + out;
    const auto picked =
        runCli("import-outline " + source("tests/data/import/ellipse-and-circle.svg") + " --element disc" + into);
    ASSERT_EQ(picked.status, 0) << picked.err;
    std::ifstream in(out);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("object").at("outline").at("kind"), "circle");
    EXPECT_DOUBLE_EQ(j.at("object").at("outline").at("radius").get<double>(), 0.02);
    in.close();
    std::filesystem::remove(out);

    const auto listed = runCli("import-outline " + source("tests/data/import/ellipse-and-circle.svg") + into);
    EXPECT_EQ(listed.status, 2);
    EXPECT_NE(listed.err.find("pick one with --element ID|INDEX:\n  0: ellipse \"oval\"\n  1: circle \"disc\""),
              std::string::npos)
        << listed.err;
    EXPECT_FALSE(std::filesystem::exists(out));

    const std::string unnamed = tempPath("drawing") + ".txt";
    std::filesystem::copy_file(source("tests/data/import/paper-example-stadium.svg"), unnamed);
    const auto sniffed = runCli("import-outline " + unnamed + into);
    EXPECT_EQ(sniffed.status, 0) << sniffed.err;
    EXPECT_TRUE(std::filesystem::exists(out));
    std::filesystem::remove(out);
    std::filesystem::remove(unnamed);
}

// Every hostile drawing: exit 2, a message naming the drawing, and the output untouched (absent
// stays absent; an existing file keeps its bytes).
TEST(SvgImportCli, HostileDrawingsWriteNothing)
{
    const std::string out = tempPath("hostile");
    const std::string into = " --into " + source("projects/paper-example.grasp.json") + " -o " + out;
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(source("tests/data/import/svg-hostile"))) {
        const auto r = runCli("import-outline " + entry.path().string() + into);
        EXPECT_EQ(r.status, 2) << entry.path();
        EXPECT_NE(r.err.find(entry.path().string() + ": "), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << entry.path();
        ++files;
    }
    EXPECT_GE(files, 25);
    {
        std::ofstream keep(out);
        keep << "kept";
    }
    const auto r = runCli("import-outline " + source("tests/data/import/svg-hostile/cusp.svg") + into);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(readWholeFile(out), "kept");
    std::filesystem::remove(out);
}
