// prehensile-cli import-outline: a DXF drawing's closed shape into a project, as a user runs it.
#include "CliRunner.h"
#include "io/ProjectFile.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using prehensile::test::runCli;

namespace {

std::string source(const std::string& relative)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/" + relative;
}

std::string tempPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() /
            ("prehensile-import-" + std::to_string(::getpid()) + "-" + name + ".grasp.json"))
        .string();
}

} // namespace

// The rounded rectangle becomes a path outline of eight segments; the fingers stay; the layout
// is reported (the paper example's fingers go into the larger rectangle: errors, exit 0).
TEST(ImportOutlineCli, WritesThePathAndReportsTheLayout)
{
    const std::string out = tempPath("rectangle");
    const auto r = runCli("import-outline " + source("tests/data/import/rounded-rectangle.dxf") + " --into " +
                          source("projects/paper-example.grasp.json") + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("errors"), std::string::npos) << r.out;
    std::ifstream in(out);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("version"), prehensile::projectFormatVersion); // written in the current format
    EXPECT_EQ(j.at("object").at("outline").at("kind"), "path");
    EXPECT_EQ(j.at("object").at("outline").at("segments").size(), 8u);
    EXPECT_EQ(j.at("fingers").size(), 2u);
    std::filesystem::remove(out);
}

// Several shapes without --element, a bad drawing, an SVG: a message, exit 2, no file.
TEST(ImportOutlineCli, RefusalsWriteNothing)
{
    const std::string out = tempPath("refused");
    const std::string into = " --into " + source("projects/paper-example.grasp.json") + " -o " + out;
    const std::pair<std::string, std::string> cases[] = {
        {"tests/data/import/rectangle-and-circle.dxf", "pick one with --element INDEX"},
        {"tests/data/import/nan-coordinate.dxf", "expected a finite number"},
        {"tests/data/import/self-intersecting.dxf", "the path crosses itself"},
        {"tests/data/import/unknown-units.dxf", "$INSUNITS"},
        {"projects/paper-example.grasp.json", "expected a .dxf drawing"},
    };
    for (const auto& [file, words] : cases) {
        const auto r = runCli("import-outline " + source(file) + into);
        EXPECT_EQ(r.status, 2) << file;
        EXPECT_NE(r.err.find(words), std::string::npos) << file << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << file;
    }
}

// Every hostile drawing (tests/data/import/hostile/outcomes.json): exit 2 with its message, and
// nothing changes: an OUT that exists keeps its bytes, no file is left beside it.
TEST(ImportOutlineCli, HostileDrawingsChangeNothing)
{
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("prehensile-import-hostile-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    const std::string out = (folder / "out.grasp.json").string();
    {
        std::ofstream before(out);
        before << "before\n";
    }
    const auto count = [&] {
        return std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator{});
    };
    const auto filesBefore = count();
    std::ifstream in(source("tests/data/import/hostile/outcomes.json"));
    const nlohmann::json outcomes = nlohmann::json::parse(in).at("files");
    for (const auto& [name, outcome] : outcomes.items()) {
        const auto r = runCli("import-outline " + source("tests/data/import/hostile/" + name) + " --into " +
                              source("projects/paper-example.grasp.json") + " -o " + out);
        EXPECT_EQ(r.status, 2) << name;
        EXPECT_NE(r.err.find(outcome.at("refused").get<std::string>()), std::string::npos) << name << ": " << r.err;
        std::ifstream after(out);
        std::string text((std::istreambuf_iterator<char>(after)), std::istreambuf_iterator<char>());
        EXPECT_EQ(text, "before\n") << name;
    }
    EXPECT_EQ(count(), filesBefore);
    EXPECT_EQ(filesBefore, 1);
    std::filesystem::remove_all(folder);
}
