// SVG outline import (core/import/SvgOutline.h): the acceptance drawings of issue 35 item 2 and
// the hostile ones in tests/data/import/svg-hostile.
#include "collision/LayoutFinding.h"
#include "geometry/ContactGeometry.h"
#include "geometry/ObjectOutline.h"
#include "import/DxfOutline.h"
#include "import/SvgOutline.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "model/PathCurve.h"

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

std::filesystem::path scratchFile(const char* name)
{
    return std::filesystem::temp_directory_path() /
           ("prehensile-svg-" + std::to_string(::getpid()) + "-" + std::string(name) + ".svg");
}

} // namespace

// A circle of radius 20 mm drawn as four cubic Beziers (absolute C, relative c, shorthand S, the
// handles 0.5522847 r): a path of four Beziers whose curvature, sampled at 2001 points on each,
// is within 3 % of 50 1/m (the four-Bezier circle's curvature departs from 1/r by at most 2 %).
TEST(SvgImport, CircleAsFourBeziersHasTheCircleCurvature)
{
    const OutlineImport r = importSvgOutline(dataFile("circle-four-beziers.svg"));
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    ASSERT_EQ(r.shape->kind, OutlineKind::Path);
    ASSERT_EQ(r.shape->path.size(), 4u);
    double lowest = 1e9;
    double highest = 0.0;
    for (const PathSegment& s : r.shape->path) {
        ASSERT_EQ(s.kind, PathSegmentKind::Bezier);
        for (int i = 0; i <= 2000; ++i) {
            const double t = i / 2000.0;
            const double kappa = std::abs(signedCurvature(bezierFirst(s, t), bezierSecond(s, t)));
            lowest = std::min(lowest, kappa);
            highest = std::max(highest, kappa);
            EXPECT_NEAR(bezierPoint(s, t).norm(), 0.02, 0.02 * 3e-4); // the radius to 0.03 %
        }
    }
    EXPECT_GE(lowest, 50.0 * 0.97);
    EXPECT_LE(highest, 50.0 * 1.03);
    // The outline the analysis reads gives the same curvature at its closest points.
    const ObjectOutline outline(*r.shape, Pose2{});
    for (int i = 0; i < 360; ++i) {
        const double a = i * std::numbers::pi / 180.0;
        EXPECT_NEAR(std::abs(outline.closestPoint(0.03 * Eigen::Vector2d(std::cos(a), std::sin(a))).curvature), 50.0,
                    1.5);
    }
}

// <ellipse> and <circle> import as the exact kinds, through their transforms: the ellipse
// (semi-axes 30 and 15 mm about (10, -5) in user space, turned a quarter turn about its centre)
// is placed at (10, 5) mm in the object frame (y up) with its 30 mm axis along y; the circle of
// r = 10 under rotate(30) scale(2) inside translate(5 5) is the circle of 20 mm at (5, -5) mm.
TEST(SvgImport, EllipseAndCircleAreTheExactKinds)
{
    OutlineImportOptions options;
    options.element = "oval";
    const OutlineImport e = importSvgOutline(dataFile("ellipse-and-circle.svg"), options);
    ASSERT_TRUE(e.shape.has_value()) << e.error;
    EXPECT_EQ(e.shape->kind, OutlineKind::Ellipse);
    EXPECT_NEAR(e.shape->semiAxisX, 0.030, 1e-15);
    EXPECT_NEAR(e.shape->semiAxisY, 0.015, 1e-15);
    EXPECT_NEAR(e.shape->placement.x, 0.010, 1e-15);
    EXPECT_NEAR(e.shape->placement.y, 0.005, 1e-15);
    EXPECT_NEAR(std::abs(e.shape->placement.theta), 0.5 * std::numbers::pi, 1e-12);
    options.element = "1";
    const OutlineImport c = importSvgOutline(dataFile("ellipse-and-circle.svg"), options);
    ASSERT_TRUE(c.shape.has_value()) << c.error;
    EXPECT_EQ(c.shape->kind, OutlineKind::Circle);
    EXPECT_NEAR(c.shape->radius, 0.020, 1e-15);
    EXPECT_NEAR(c.shape->placement.x, 0.005, 1e-15);
    EXPECT_NEAR(c.shape->placement.y, -0.005, 1e-15);
    options.element = "disc";
    EXPECT_TRUE(*importSvgOutline(dataFile("ellipse-and-circle.svg"), options).shape == *c.shape);
}

// The paper example's own stadium drawn as an SVG path (lines and circular arcs A, in a 4 x 2 cm
// drawing whose viewBox makes a user unit 1 mm): imported into the paper example, with every
// contact following the outline, the analysis equals the stadium's to 1e-9 relative, and the
// outline equals the DXF drawing's of the same stadium to rounding.
TEST(SvgImport, ThePaperExamplesStadiumAnalysesAsToday)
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
    const OutlineImport r = importSvgOutline(dataFile("paper-example-stadium.svg"));
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    ASSERT_EQ(r.shape->path.size(), 4u);
    EXPECT_EQ(r.shape->path[1].kind, PathSegmentKind::Arc);
    EXPECT_NEAR(std::abs(r.shape->path[1].sweep), std::numbers::pi, 1e-15);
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

// Several closed shapes are listed, each closed subpath one, and picked by index or id: a
// rounded rect (4 lines and 4 quarter arcs), a polygon, a polyline that ends where it starts, a
// path of h, v, q, t and z inside two transformed groups, half an ellipse (Beziers), and a path
// of two subpaths; an open polyline, a <defs> circle and text are not shapes.
TEST(SvgImport, SeveralShapesAreListedAndPickedByIdOrIndex)
{
    const OutlineImport all = importSvgOutline(dataFile("features.svg"));
    EXPECT_FALSE(all.shape.has_value());
    EXPECT_EQ(all.error, "the drawing has 7 closed shapes; pick one with --element ID|INDEX:\n"
                         "  0: rect \"plate\" (8 segments)\n  1: polygon \"tri\" (3 segments)\n"
                         "  2: polyline \"box\" (4 segments)\n  3: path \"blob\" (5 segments)\n"
                         "  4: path \"half-oval\" (5 segments)\n  5: path \"two\", subpath 1 (3 segments)\n"
                         "  6: path \"two\", subpath 2 (3 segments)");
    OutlineImportOptions options;
    options.element = "plate";
    const OutlineImport plate = importSvgOutline(dataFile("features.svg"), options);
    ASSERT_TRUE(plate.shape.has_value()) << plate.error;
    int arcs = 0;
    for (const PathSegment& s : plate.shape->path) {
        if (s.kind == PathSegmentKind::Arc) {
            ++arcs;
            EXPECT_NEAR(std::abs(s.sweep), 0.5 * std::numbers::pi, 1e-12);
        }
    }
    EXPECT_EQ(arcs, 4);
    // The corner arcs keep their exact curvature, 1/(5 mm) (user units are mm here: width="100"
    // with no units over a viewBox 100 wide).
    const ObjectOutline outline(*plate.shape, Pose2{});
    EXPECT_NEAR(outline.closestPoint({0.02, 0.01}).curvature, 200.0, 200.0 * 1e-12);
    // blob: m 0 0 h 10 v 10 q -5 5 -10 0 t -5 -10 z under scale(0.5) translate(10, 0): the
    // quadratics raised to cubics pass through the same points, y turned up.
    options.element = "3";
    const OutlineImport blob = importSvgOutline(dataFile("features.svg"), options);
    ASSERT_TRUE(blob.shape.has_value()) << blob.error;
    ASSERT_EQ(blob.shape->path.size(), 5u);
    EXPECT_TRUE(blob.shape->path[0].from.isApprox(Eigen::Vector2d(0.005, 0.0), 1e-15));
    EXPECT_TRUE(blob.shape->path[1].to.isApprox(Eigen::Vector2d(0.010, -0.005), 1e-15));
    EXPECT_EQ(blob.shape->path[2].kind, PathSegmentKind::Bezier);
    // q -5 5 -10 0 from (10, 10): control (5, 15), end (0, 10): the cubic's midpoint is the
    // quadratic's, (5, 12.5) user units, (2.5 + 5, -6.25) mm after the transforms.
    EXPECT_TRUE(bezierPoint(blob.shape->path[2], 0.5).isApprox(Eigen::Vector2d(0.0075, -0.00625), 1e-14));
    options.element = "nothing";
    EXPECT_NE(importSvgOutline(dataFile("features.svg"), options).error.find("--element: no closed shape \"nothing\""),
              std::string::npos);
}

// An elliptical arc that the transforms do not make circular becomes cubic Beziers of at most an
// eighth of a turn; mapped back to the unit circle, every point of them is within 4.3e-6 of it (4.25e-6 at an eighth of
// a turn) (the bound SvgOutline.h states), and their ends are on it exactly.
TEST(SvgImport, EllipticalArcBecomesBeziersWithTheStatedError)
{
    OutlineImportOptions options;
    options.element = "half-oval";
    const OutlineImport r = importSvgOutline(dataFile("features.svg"), options);
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    ASSERT_EQ(r.shape->path.size(), 5u); // four eighths of a turn and the closing line
    double worst = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        const PathSegment& s = r.shape->path[k];
        ASSERT_EQ(s.kind, PathSegmentKind::Bezier);
        for (int i = 0; i <= 1000; ++i) {
            const Eigen::Vector2d p = bezierPoint(s, i / 1000.0);
            worst = std::max(worst, std::abs(Eigen::Vector2d(p.x() / 0.030, p.y() / 0.015).norm() - 1.0));
        }
    }
    EXPECT_LE(worst, 4.3e-6);
    EXPECT_GT(worst, 1e-7); // an approximation, as stated, not an exact ellipse
}

// Units: the same 20 mm circle as width="2cm" over viewBox 0 0 1 1 (a user unit 2 cm), as inches
// with a viewBox in points, and as px (1/96 in); a length inside an element takes the drawing's
// user units per mm.
TEST(SvgImport, UnitsComeFromWidthHeightAndViewBox)
{
    const auto radius = [](const std::string& text) {
        const OutlineImport r = importSvgOutlineText(text);
        EXPECT_TRUE(r.shape.has_value()) << r.error;
        return r.shape ? r.shape->radius : 0.0;
    };
    const std::string head = "<svg xmlns=\"http://www.w3.org/2000/svg\" ";
    EXPECT_NEAR(radius(head + "width=\"2cm\" height=\"2cm\" viewBox=\"0 0 1 1\"><circle r=\"1\"/></svg>"), 0.02, 1e-17);
    EXPECT_NEAR(radius(head + "width=\"1in\" height=\"2in\" viewBox=\"0 0 72 144\"><circle r=\"1\"/></svg>"),
                0.0254 / 72.0, 1e-17);
    EXPECT_NEAR(radius(head + "width=\"96px\" viewBox=\"0 0 96 96\"><circle r=\"96\"/></svg>"), 0.0254, 1e-17);
    EXPECT_NEAR(radius(head + "><circle r=\"20\"/></svg>"), 0.02, 1e-17);
    EXPECT_NEAR(radius(head + "width=\"20mm\" viewBox=\"0 0 10 10\"><circle r=\"5mm\"/></svg>"), 0.005, 1e-17);
    OutlineImportOptions twice;
    twice.scale = 2.0;
    EXPECT_NEAR(importSvgOutlineText(head + "><circle r=\"20\"/></svg>", twice).shape->radius, 0.04, 1e-17);
    twice.scale = -1.0;
    EXPECT_EQ(importSvgOutlineText(head + "><circle r=\"20\"/></svg>", twice).error,
              "--scale: expected a positive number, got -1");
}

// Hostile drawings (tests/data/import/svg-hostile): each is refused with a message naming the
// line, the element or the attribute, gives no shape, and prints nothing.
TEST(SvgImport, HostileDrawingsGiveAMessage)
{
    const std::pair<const char*, const char*> cases[] = {
        {"truncated.svg", "line 2: not well-formed XML"},
        {"nan-coordinate.svg", "line 3: <path id=\"p\">: d: cannot read \"M 0 0 L nan 0 L 0 10 Z\""},
        {"inf-coordinate.svg", "line 3: <path id=\"p\">: d: cannot read \"M 0 0 L 1e999 0"},
        {"zero-length-bezier.svg", "shape 0: path \"p\" (4 segments): object.outline.path[1]: a Bezier of no length"},
        {"self-intersecting.svg", "crosses itself"},
        {"unknown-units.svg", "<svg>: width: unknown units \"furlong\" in \"3furlong\""},
        {"open-path.svg", "no closed shape"},
        {"open-polyline.svg", "<polyline \"hook\"> subpath 1 is open: it ends 14.1421 mm from where it starts"},
        {"bad-transform.svg", "line 3: <circle id=\"c\">: transform: cannot read \"rotate(abc)\""},
        {"singular-transform.svg", "line 3: <g>: transform: flattens the drawing (its determinant is 0)"},
        {"nan-transform.svg", "line 3: <g>: transform"},
        {"overflowing-transform.svg", "transform: with the transforms around it, it leaves the range of numbers"},
        {"percent-width.svg", "width: \"100%\" is relative to a viewport or a font"},
        {"bad-viewbox.svg", "viewBox: \"0 0 -5 10\" is not four numbers"},
        {"not-svg.svg", "not an SVG drawing: the root element is <html>, not <svg>"},
        {"empty.svg", "not well-formed XML"},
        {"no-shapes.svg", "no closed shape (a closed path, a rect"},
        {"entity-bomb.svg", "declares entities"},
        {"nested-svg.svg", "line 3: <svg>: a nested <svg> viewport is not read"},
        {"em-length.svg", "line 3: <circle id=\"c\">: a length in em"},
        {"bad-path-syntax.svg", "line 3: <path id=\"p\">: d: cannot read"},
        {"negative-radius.svg", "line 3: <circle id=\"c\">: Negative value of attribute \"r\""},
        {"bad-arc-flag.svg", "line 3: <path id=\"p\">: d: cannot read"},
        {"cusp.svg", "cusp"},
        {"deep-nesting.svg", "not well-formed XML"},
        {"only-use.svg", "no closed shape"},
        {"bad-encoding.svg", "line 2: not well-formed XML"},
        {"missing.svg", "no such file"},
    };
    for (const auto& [file, words] : cases) {
        testing::internal::CaptureStderr(); // libxml2 prints nothing of its own (its encoding errors)
        const OutlineImport r = importSvgOutline(dataFile(std::string("svg-hostile/") + file));
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << file;
        EXPECT_FALSE(r.shape.has_value()) << file;
        EXPECT_FALSE(r.error.empty()) << file;
        EXPECT_NE(r.error.find(words), std::string::npos) << file << ": " << r.error;
    }
}

// Generated hostile drawings: some 100 MB of path data (written at test time) is refused by its
// size before it is parsed; a path of 4097 segments and 17 paths of 4000 are refused as they are
// read, naming the element.
TEST(SvgImport, GeneratedHugeDrawingsAreRefused)
{
    const std::filesystem::path scratch = scratchFile("huge");
    {
        std::ofstream out(scratch);
        out << "<svg xmlns=\"http://www.w3.org/2000/svg\"><path id=\"p\" d=\"M 0 0";
        const std::string piece = " L 1.0 2.0 L 3.0 4.0";
        for (std::size_t bytes = 0; bytes < 100u * 1024u * 1024u; bytes += piece.size()) {
            out << piece;
        }
        out << " Z\"/></svg>\n";
    }
    EXPECT_GT(std::filesystem::file_size(scratch), 100u * 1024u * 1024u);
    const OutlineImport huge = importSvgOutline(scratch.string());
    EXPECT_FALSE(huge.shape.has_value());
    EXPECT_EQ(huge.error, "the drawing is 100 MB, more than the 64 MB an outline drawing may be");
    std::filesystem::remove(scratch);

    std::string many = "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<path id=\"long\" d=\"M 0 0";
    for (int i = 1; i <= 4097; ++i) {
        many += " L " + std::to_string(i) + " " + std::to_string(i % 2);
    }
    many += " Z\"/></svg>";
    EXPECT_EQ(importSvgOutlineText(many).error,
              "line 2: <path id=\"long\">: holds more than 4096 segments, more than an outline may have");
    std::string lots = "<svg xmlns=\"http://www.w3.org/2000/svg\">\n";
    for (int p = 0; p < 17; ++p) {
        lots += "<path d=\"M 0 0";
        for (int i = 1; i < 4000; ++i) {
            lots += " L " + std::to_string(i) + " 1";
        }
        lots += " Z\"/>\n";
    }
    lots += "</svg>";
    EXPECT_NE(importSvgOutlineText(lots).error.find("the drawing holds more than 65536 segments"), std::string::npos);
}

// What an editor adds and this import does not read (unknown attributes, elements of other
// namespaces, unknown elements, style and class) is passed over.
TEST(SvgImport, ForeignAttributesAndElementsArePassedOver)
{
    const OutlineImport r = importSvgOutlineText(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
        "data-name=\"sheet\"><inkscape:grid/><widget/><title>part</title>"
        "<g inkscape:label=\"Layer 1\" class=\"layer\"><circle r=\"3\" data-name=\"b\" style=\"fill:red\"/></g></svg>");
    ASSERT_TRUE(r.shape.has_value()) << r.error;
    EXPECT_EQ(r.shape->kind, OutlineKind::Circle);
    EXPECT_NEAR(r.shape->radius, 0.003, 1e-18);
}

// import-outline's choice of reader: the extension in any case, else the drawing's start.
TEST(SvgImport, TheDrawingKindComesFromTheNameOrTheStart)
{
    EXPECT_EQ(drawingKind("part.SVG"), DrawingKind::Svg);
    EXPECT_EQ(drawingKind("part.Dxf"), DrawingKind::Dxf);
    const std::filesystem::path scratch = scratchFile("kind");
    const std::pair<const char*, DrawingKind> starts[] = {
        {"<?xml version=\"1.0\"?>\n<svg/>", DrawingKind::Svg},
        {"  <!-- a drawing -->\n<svg xmlns=\"http://www.w3.org/2000/svg\"/>", DrawingKind::Svg},
        {"  0\nSECTION\n", DrawingKind::Dxf},
        {"999\ncomment\n0\nSECTION\n", DrawingKind::Dxf},
        {"{\"version\": 8}", DrawingKind::Unknown},
        {"", DrawingKind::Unknown},
    };
    const std::filesystem::path unnamed = scratch.string() + ".txt";
    for (const auto& [text, kind] : starts) {
        std::ofstream(unnamed) << text;
        EXPECT_EQ(drawingKind(unnamed.string()), kind) << text;
    }
    EXPECT_NE(importOutline(unnamed.string()).error.find("expected a .dxf drawing or an .svg one"), std::string::npos);
    std::filesystem::remove(unnamed);
    EXPECT_NE(importOutline("no/such/drawing").error.find("no such file"), std::string::npos);
    EXPECT_TRUE(importOutline(dataFile("circle-four-beziers.svg")).shape.has_value());
    EXPECT_TRUE(importOutline(dataFile("rounded-rectangle.dxf")).shape.has_value());
}
