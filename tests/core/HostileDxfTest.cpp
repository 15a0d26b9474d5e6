// Hostile DXF drawings (tests/data/import/hostile/, outcomes.json): each is refused with its
// message, naming the line, the entity or the shape, and gives no shape; a tiny bulge reads as a
// line; and 100 MB of polyline vertices generated at test time are refused as they are read.
#include "import/DxfOutline.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

using namespace prehensile;

namespace {

std::string hostileFolder()
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/tests/data/import/hostile/";
}

} // namespace

TEST(HostileDxf, EachDrawingIsRefusedWithItsMessage)
{
    std::ifstream in(hostileFolder() + "outcomes.json");
    const nlohmann::json outcomes = nlohmann::json::parse(in).at("files");
    int drawings = 0;
    for (const auto& entry : std::filesystem::directory_iterator(hostileFolder())) {
        if (entry.path().extension() != ".dxf") {
            continue;
        }
        ++drawings;
        const std::string name = entry.path().filename().string();
        ASSERT_TRUE(outcomes.contains(name)) << name << " has no outcome in outcomes.json";
        const std::string expected = outcomes.at(name).at("refused");
        const OutlineImport r = importDxfOutline(entry.path().string());
        EXPECT_FALSE(r.shape.has_value()) << name;
        // A message about a line starts with the file's name, as the CLI prints it.
        const std::string quoted = "\"" + entry.path().string() + "\" ";
        const std::string message = r.error.rfind(quoted, 0) == 0 ? r.error.substr(quoted.size()) : r.error;
        EXPECT_EQ(message, expected) << name;
        // The stream entrance (the fuzzer's) gives the same message, without the file's name.
        std::ifstream drawing(entry.path(), std::ios::binary);
        EXPECT_EQ(importDxfOutline(drawing).error, expected) << name;
    }
    EXPECT_EQ(drawings, static_cast<int>(outcomes.size()));
    EXPECT_GE(drawings, 25);
}

// A bulge of 1e-300 bows its edge by 1e-300 of its length: read as a line, so the triangle is
// three lines (an arc of radius 1e301 mm could not be placed in doubles).
TEST(HostileDxf, TinyBulgeIsALine)
{
    const OutlineImport r = importDxfOutline(std::string(PREHENSILE_SOURCE_DIR) + "/tests/data/import/tiny-bulge.dxf");
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    ASSERT_EQ(r.shape->path.size(), 3u);
    for (const PathSegment& s : r.shape->path) {
        EXPECT_EQ(s.kind, PathSegmentKind::Line);
    }
}

// 100 MB of LWPOLYLINE vertices under a declared count of 4096: refused naming the polyline's line
// (the count does not match), read a line at a time.
TEST(HostileDxf, HundredMegabytesOfVerticesAreRefused)
{
    const std::filesystem::path scratch =
        std::filesystem::temp_directory_path() / ("prehensile-hostile-" + std::to_string(::getpid()) + ".dxf");
    std::size_t written = 0;
    {
        std::ofstream out(scratch);
        out << "0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n8\n0\n90\n4096\n70\n1\n";
        const std::string vertex = "10\n1.0\n20\n2.0\n";
        for (std::size_t bytes = 0; bytes < 100u * 1024u * 1024u; bytes += vertex.size()) {
            out << vertex;
            ++written;
        }
        out << "0\nENDSEC\n0\nEOF\n";
    }
    EXPECT_GT(std::filesystem::file_size(scratch), 100u * 1024u * 1024u);
    const OutlineImport r = importDxfOutline(scratch.string());
    EXPECT_FALSE(r.shape.has_value());
    EXPECT_NE(r.error.find("line 6: the LWPOLYLINE there declares 4096 vertices (group code 90) but has " +
                           std::to_string(written)),
              std::string::npos)
        << r.error;
    std::filesystem::remove(scratch);
}
