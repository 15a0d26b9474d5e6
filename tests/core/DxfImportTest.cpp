#include "collision/LayoutFinding.h"
#include "geometry/ContactGeometry.h"
#include "geometry/ObjectOutline.h"
#include "import/DxfOutline.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <unistd.h>

using namespace prehensile;

namespace {

std::string dataFile(const std::string& name)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/tests/data/import/" + name;
}

std::string readWholeFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The rounded rectangle of the drawings: 40 x 20 mm, corners of 5 mm, centred on the origin.
void expectRoundedRectangle(const ObjectShape& s)
{
    ASSERT_EQ(s.kind, OutlineKind::Path);
    ASSERT_EQ(s.path.size(), 8u);
    int arcs = 0;
    for (const PathSegment& p : s.path) {
        if (p.kind == PathSegmentKind::Arc) {
            ++arcs;
            EXPECT_NEAR(std::abs(p.sweep), 0.5 * std::numbers::pi, 1e-15);
        }
    }
    EXPECT_EQ(arcs, 4);
    const ObjectOutline outline(s, Pose2{});
    // Exact curvatures: 1/(5 mm) on the corners (to rounding of the bulge, 1e-12 relative), 0 on
    // the flats; the signed distance of a point 10 mm off a flat and 10 mm off a corner.
    EXPECT_EQ(outline.closestPoint({0.0, -0.02}).curvature, 0.0);
    EXPECT_NEAR(outline.closestPoint({0.0, -0.02}).signedDistance, 0.01, 1e-15);
    const Eigen::Vector2d corner(0.015 + 0.015 / std::sqrt(2.0), 0.005 + 0.015 / std::sqrt(2.0));
    EXPECT_NEAR(outline.closestPoint(corner).curvature, 200.0, 200.0 * 1e-12);
    EXPECT_NEAR(outline.closestPoint(corner).signedDistance, 0.01, 1e-15);
}

} // namespace

TEST(DxfImport, LwpolylineWithBulgesGivesLinesAndArcsWithExactCurvatures)
{
    const OutlineImport r = importDxfOutline(dataFile("rounded-rectangle.dxf"));
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    expectRoundedRectangle(*r.shape);
}

TEST(DxfImport, LinesAndArcsThatJoinAreOnePath)
{
    const OutlineImport r = importDxfOutline(dataFile("lines-and-arcs.dxf"));
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    expectRoundedRectangle(*r.shape);
}

TEST(DxfImport, SeveralShapesAreListedAndPickedByIndex)
{
    const OutlineImport all = importDxfOutline(dataFile("rectangle-and-circle.dxf"));
    EXPECT_FALSE(all.shape.has_value());
    EXPECT_EQ(all.error, "the drawing has 2 closed shapes; pick one with --element INDEX:\n  0: POLYLINE (8 "
                         "segments)\n  1: CIRCLE");
    OutlineImportOptions options;
    options.element = "1";
    options.scale = 2.0;
    const OutlineImport circle = importDxfOutline(dataFile("rectangle-and-circle.dxf"), options);
    ASSERT_TRUE(circle.shape.has_value()) << circle.error;
    EXPECT_EQ(circle.shape->kind, OutlineKind::Circle);
    EXPECT_NEAR(circle.shape->radius, 0.04, 1e-17);
    EXPECT_NEAR(circle.shape->placement.x, 0.1, 1e-17);
    options.element = "2";
    EXPECT_NE(
        importDxfOutline(dataFile("rectangle-and-circle.dxf"), options).error.find("--element: no closed shape \"2\""),
        std::string::npos);
}

// Hostile drawings: each gives a message and no shape.
TEST(DxfImport, HostileDrawingsGiveAMessage)
{
    const std::pair<const char*, const char*> cases[] = {
        {"unknown-units.dxf", "$INSUNITS: the drawing's units (code 14) are not inches, feet, mm, cm or m"},
        {"truncated.dxf", ""},
        {"nan-coordinate.dxf", "line 28: group code 10 holds \"nan\", expected a finite number"},
        {"self-intersecting.dxf", "the path crosses itself"},
        {"no-closed-shape.dxf", "no closed shape"},
        {"not-dxf.dxf", ""},
        {"missing.dxf", "no such file"},
    };
    for (const auto& [file, words] : cases) {
        const OutlineImport r = importDxfOutline(dataFile(file));
        EXPECT_FALSE(r.shape.has_value()) << file;
        EXPECT_FALSE(r.error.empty()) << file;
        EXPECT_NE(r.error.find(words), std::string::npos) << file << ": " << r.error;
    }
}

// The paper example's own stadium (radius 10 mm, end centres 20 mm apart) drawn as a DXF
// LWPOLYLINE of two lines and two half-circles (bulge 1): imported into the paper example, with
// every contact following the outline, the analysis equals the stadium's to 1e-9 relative (the
// arcs' centres and radii are recomputed from the bulges: rounding, 1e-16).
TEST(DxfImport, ThePaperExamplesStadiumAnalysesAsToday)
{
    const LoadResult loaded =
        parseProject(readWholeFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json"));
    ASSERT_TRUE(loaded.ok()) << loaded.error.message;
    Grasp today = *loaded.grasp;
    for (Finger& f : today.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.kappaObjectFromOutline = true;
            }
        }
    }
    Grasp imported = today;
    const OutlineImport r = importDxfOutline(dataFile("paper-example-stadium.dxf"));
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    imported.objectShape = *r.shape;
    deriveContactGeometry(today);
    deriveContactGeometry(imported);
    const Analysis a = analyze(today);
    const Analysis b = analyze(imported);
    const double scale = a.stiffness.cwiseAbs().maxCoeff();
    EXPECT_LE((a.stiffness - b.stiffness).cwiseAbs().maxCoeff(), 1e-9 * scale);
    EXPECT_LE((a.eigenvalues - b.eigenvalues).cwiseAbs().maxCoeff(), 1e-9 * scale);
    EXPECT_LE((a.wrench - b.wrench).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, a.wrench.cwiseAbs().maxCoeff()));
    EXPECT_EQ(a.verdict, b.verdict);
    EXPECT_EQ(checkLayout(today).size(), checkLayout(imported).size());
}

// A whole ELLIPSE (in cm here: $INSUNITS 5) is the exact ellipse: semi-axes 30 cm along its major
// axis (turned a quarter turn) and 15 cm, placed at its centre.
TEST(DxfImport, WholeEllipseIsTheExactKind)
{
    const OutlineImport r = importDxfOutline(dataFile("ellipse.dxf"));
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    EXPECT_EQ(r.shape->kind, OutlineKind::Ellipse);
    EXPECT_NEAR(r.shape->semiAxisX, 0.30, 1e-15);
    EXPECT_NEAR(r.shape->semiAxisY, 0.15, 1e-15);
    EXPECT_NEAR(r.shape->placement.x, 0.05, 1e-15);
    EXPECT_NEAR(r.shape->placement.y, -0.03, 1e-15);
    EXPECT_NEAR(r.shape->placement.theta, 0.5 * std::numbers::pi, 1e-15);
}

// Generated hostile drawings: each of the rounded rectangle's 16 coordinates made "nan", "inf",
// "1e999" or "12abc" in turn (64 drawings), each refused naming its line; and some 100 MB of
// LINE entities (written to a temporary file at test time), refused once past 4096 segments
// without holding the drawing.
TEST(DxfImport, GeneratedHostileDrawingsGiveAMessage)
{
    const std::string text = readWholeFile(dataFile("rounded-rectangle.dxf"));
    std::vector<std::string> lines;
    std::stringstream in(text);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    const std::filesystem::path scratch =
        std::filesystem::temp_directory_path() / ("prehensile-dxf-" + std::to_string(::getpid()) + ".dxf");
    int refused = 0;
    for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
        if (lines[k] != "10" && lines[k] != "20") {
            continue;
        }
        for (const char* bad : {"nan", "inf", "1e999", "12abc"}) {
            std::ofstream out(scratch);
            for (std::size_t i = 0; i < lines.size(); ++i) {
                out << (i == k + 1 ? std::string(bad) : lines[i]) << "\n";
            }
            out.close();
            const OutlineImport r = importDxfOutline(scratch.string());
            EXPECT_FALSE(r.shape.has_value()) << bad << " at line " << k + 2;
            EXPECT_NE(r.error.find("line " + std::to_string(k + 2) + ": group code " + lines[k] + " holds \"" + bad +
                                   "\", expected a finite number"),
                      std::string::npos)
                << r.error;
            ++refused;
        }
    }
    EXPECT_EQ(refused, 64);
    {
        std::ofstream out(scratch);
        out << "0\nSECTION\n2\nENTITIES\n";
        const std::string line = "0\nLINE\n8\n0\n10\n1.0\n20\n2.0\n11\n3.0\n21\n4.0\n";
        for (std::size_t bytes = 0; bytes < 100u * 1024u * 1024u; bytes += line.size()) {
            out << line;
        }
        out << "0\nENDSEC\n0\nEOF\n";
    }
    EXPECT_GT(std::filesystem::file_size(scratch), 100u * 1024u * 1024u);
    const OutlineImport huge = importDxfOutline(scratch.string());
    EXPECT_FALSE(huge.shape.has_value());
    EXPECT_NE(huge.error.find("has lines and arcs of more than 4096 segments"), std::string::npos) << huge.error;
    std::filesystem::remove(scratch);
}

// The stream entrance (the DXF fuzzer's) reads as the file does and checks the same numbers.
TEST(DxfImport, StreamReadsAsTheFile)
{
    std::istringstream good(readWholeFile(dataFile("rounded-rectangle.dxf")));
    const OutlineImport r = importDxfOutline(good);
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    EXPECT_TRUE(*r.shape == *importDxfOutline(dataFile("rounded-rectangle.dxf")).shape);
    std::istringstream bad(readWholeFile(dataFile("nan-coordinate.dxf")));
    EXPECT_EQ(importDxfOutline(bad).error, "line 28: group code 10 holds \"nan\", expected a finite number");
    std::istringstream empty("");
    EXPECT_FALSE(importDxfOutline(empty).error.empty());
}
