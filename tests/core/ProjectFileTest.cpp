// The project file: round trips, the canonical text, and one expected message per bad file.
#include "io/ProjectFile.h"
#include "io/JsonDocument.h"
#include "io/JsonReader.h"
#include "io/ProjectMigration.h"

#include "LayoutTestGrasps.h"
#include "TestGrasps.h"
#include "geometry/ContactGeometry.h"
#include "geometry/OutlineContacts.h"
#include "mechanics/Analysis.h"

#include <gtest/gtest.h>

#include <regex>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace prehensile {
namespace {

std::string sourcePath(const std::string& relative)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/" + relative;
}

/// A scratch directory of this test process, removed at the end of each test.
class TempDir {
public:
    TempDir()
        : path_(std::filesystem::temp_directory_path() /
                ("prehensile-projectfile-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++)))
    {
        std::filesystem::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string file(const std::string& name, const std::string& content) const
    {
        const std::filesystem::path p = path_ / name;
        std::ofstream(p, std::ios::binary) << content;
        return p.string();
    }
    std::string path() const { return path_.string(); }

private:
    static inline int counter_ = 0;
    std::filesystem::path path_;
};

Contact makeContact(double position, Side side, double kappaObject, double kappaFinger)
{
    Contact c;
    c.position = position;
    c.side = side;
    c.surfaceOffset = 0.004;
    c.kappaObject = kappaObject;
    c.kappaFinger = kappaFinger;
    c.surfaceStiffness = Eigen::Vector3d(500.0, 450.0, 10.0).asDiagonal();
    c.normalForce = 1.5;
    return c;
}

Joint makeJoint(JointType type, double q0, double length)
{
    Joint j;
    j.type = type;
    j.initialValue = q0;
    j.stiffness = type == JointType::Revolute ? 10.0 : 800.0;
    j.link.length = length;
    j.link.thickness = 0.008;
    return j;
}

/// A grasp that uses every feature of the file: a palm-only finger, prismatic joints, two
/// contacts on a link, a full S_p, tilted normals, negative and zero curvatures, offset angles,
/// an outline with a placement, numbers without a short decimal form, non-ASCII names.
Grasp everyFeatureGrasp()
{
    Grasp g;
    g.name = "Every feature: Greifer \xc3\xbc \xe2\x80\x94 \"quoted\"";
    g.description = "line one\nline two\ttabbed";
    g.objectPose = {0.001, std::numbers::sqrt2 / 70.0, -std::numbers::pi / 11.0};
    g.objectShape.kind = OutlineKind::RoundedPolygon;
    g.objectShape.placement = {0.0005, -0.00025, 0.1};
    g.objectShape.radius = 0.002;
    g.objectShape.vertices = {{-0.01, -0.01}, {0.01, -0.01}, {0.012, 0.01}, {-0.01, 1.0 / 90.0}};

    Finger revolute;
    revolute.name = "right";
    revolute.base = {0.02, 0.0, 0.0};
    revolute.baseContacts.push_back(makeContact(0.0, Side::Left, 100.0, 0.0));
    Joint first = makeJoint(JointType::Revolute, std::numbers::pi / 3.0, 0.03);
    first.offsetAngle = -0.25;
    Contact twoOnALink = makeContact(0.01, Side::Left, -50.0, 200.0); // concave object surface
    twoOnALink.normalTilt = 0.0625;
    twoOnALink.surfaceStiffness << 500.0, 20.0, 1.0, //
        20.0, 400.0, -2.0,                           //
        1.0, -2.0, 10.0;
    first.link.contacts.push_back(twoOnALink);
    Contact second = makeContact(0.025, Side::Right, 100.0, 1.0 / 3.0);
    second.normalTilt = -0.1;
    second.kappaObjectFromOutline = true;
    first.link.contacts.push_back(second);
    revolute.joints.push_back(first);
    revolute.joints.push_back(makeJoint(JointType::Revolute, 0.0, 0.025)); // a link without contacts
    g.fingers.push_back(revolute);

    Finger prismatic;
    prismatic.name = "slider";
    prismatic.base = {-0.02, 0.0, std::numbers::pi / 2.0};
    prismatic.joints.push_back(makeJoint(JointType::Prismatic, 0.015, 0.0));
    Joint jaw = makeJoint(JointType::Prismatic, -0.002, 0.01);
    jaw.offsetAngle = -std::numbers::pi / 2.0;
    jaw.link.contacts.push_back(makeContact(0.005, Side::Right, 100.0, -20.0));
    prismatic.joints.push_back(jaw);
    g.fingers.push_back(prismatic);

    Finger palm; // no joints: contacts on the fixed base only
    palm.base = {0.0, -0.005, 0.0};
    palm.baseContacts.push_back(makeContact(0.0, Side::Left, 100.0, 0.0));
    palm.baseContacts.push_back(makeContact(0.004, Side::Left, 100.0, 0.0));
    g.fingers.push_back(palm);
    deriveContactGeometry(g); // as every grasp that loads: a kappa_o that follows the outline is its value
    return g;
}

Grasp parsed(const std::string& text)
{
    const LoadResult r = parseProject(text);
    EXPECT_TRUE(r.ok()) << r.error.message;
    return r.ok() ? *r.grasp : Grasp{};
}

// ---------------------------------------------------------------------------------------------
// Round trips and the canonical text

TEST(ProjectFile, TheShippedPaperExampleIsTheOneDefinition)
{
    // projects/paper-example.grasp.json is model/PaperExample's grasp, value for value and byte for
    // byte: the editor, the tests and the file cannot drift apart.
    // Since version 7 its pads are profile segments its contacts lie on (padsToProfile).
    std::ifstream in(sourcePath("projects/paper-example.grasp.json"), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Grasp profiled = paperExample();
    for (Finger& f : profiled.fingers) {
        for (Joint& j : f.joints) {
            padsToProfile(j.link);
        }
    }
    EXPECT_EQ(parsed(text), profiled);
    EXPECT_EQ(serializeProject(profiled), text);
}

TEST(ProjectFile, PaperExampleRoundTripsExactly)
{
    const Grasp g = test::paperExample();
    EXPECT_EQ(parsed(serializeProject(g)), g);
}

TEST(ProjectFile, EveryFeatureRoundTripsExactly)
{
    const Grasp g = everyFeatureGrasp();
    const std::string text = serializeProject(g);
    EXPECT_EQ(parsed(text), g);
    EXPECT_EQ(serializeProject(parsed(text)), text);
}

TEST(ProjectFile, EachOutlineKindRoundTrips)
{
    Grasp g = test::paperExample();
    std::vector<ObjectShape> shapes(5);
    shapes[1].kind = OutlineKind::Circle;
    shapes[1].radius = 0.015;
    shapes[2].kind = OutlineKind::Ellipse;
    shapes[2].semiAxisX = 0.02;
    shapes[2].semiAxisY = 0.01;
    shapes[2].placement = {0.001, 0.002, 0.3};
    shapes[3].kind = OutlineKind::Stadium;
    shapes[3].radius = 0.01;
    shapes[3].length = 0.02;
    shapes[4].kind = OutlineKind::RoundedPolygon;
    shapes[4].radius = 0.0; // a sharp polygon
    shapes[4].vertices = {{0.0, 0.0}, {0.02, 0.0}, {0.0, 0.02}};
    shapes.push_back(shapes[4]); // clockwise: the same outline, kept as given
    std::reverse(shapes[5].vertices.begin(), shapes[5].vertices.end());
    for (const ObjectShape& shape : shapes) {
        g.objectShape = shape;
        const std::string text = serializeProject(g);
        EXPECT_EQ(parsed(text), g) << text;
        EXPECT_EQ(text.find("\"outline\"") != std::string::npos, shape.kind != OutlineKind::None);
    }
}

TEST(ProjectFile, ArbitraryDoublesReadBackBitExactly)
{
    std::mt19937_64 random(20240611);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-12, 6);
    auto draw = [&] { return std::ldexp(unit(random), exponent(random)); };
    for (int trial = 0; trial < 50; ++trial) {
        Grasp g = everyFeatureGrasp();
        g.objectPose = {draw(), draw(), draw()};
        for (Finger& f : g.fingers) {
            f.base = {draw(), draw(), draw()};
            for (Joint& j : f.joints) {
                j.offsetAngle = draw();
                j.initialValue = draw();
                j.stiffness = std::abs(draw()) + 1e-3;
                for (Contact& c : j.link.contacts) {
                    c.position = draw();
                    c.normalTilt = draw();
                    c.kappaFinger = std::abs(draw());
                    c.kappaObject = std::abs(draw()) + 1.0;
                    c.normalForce = std::abs(draw()) + 1e-3;
                }
            }
        }
        deriveContactGeometry(g); // the contacts moved on the outline
        EXPECT_EQ(parsed(serializeProject(g)), g) << "trial " << trial;
    }
}

/// The canonical text of a small grasp, written out by hand: key order, defaults written,
/// S_p off-diagonals only when non-zero, two-space indent, final newline.
const char* const canonicalText = R"({
  "format": "prehensile-grasp",
  "version": 9,
  "name": "canonical",
  "description": "",
  "object": {
    "pose": {
      "x": 0.0,
      "y": 0.02,
      "theta": 0.0
    },
    "outline": {
      "kind": "stadium",
      "placement": {
        "x": 0.0,
        "y": 0.0,
        "theta": 0.0
      },
      "radius": 0.01,
      "length": 0.02
    }
  },
  "fingers": [
    {
      "name": "right",
      "base": {
        "x": 0.01,
        "y": 0.0,
        "theta": 0.0
      },
      "contacts": [],
      "joints": [
        {
          "type": "revolute",
          "offset_angle": 0.0,
          "q0": 0.7853981633974483,
          "stiffness": 10.0,
          "length": 0.03,
          "thickness": 0.008,
          "contacts": [
            {
              "position": 0.015,
              "side": "left",
              "surface_offset": 0.005,
              "normal_tilt": 0.0,
              "kappa_f": 200.0,
              "kappa_o": 100.0,
              "kappa_o_from_outline": false,
              "surface_stiffness": {
                "x": 500.0,
                "y": 500.0,
                "zeta": 10.0
              },
              "normal_force": 2.0
            }
          ]
        }
      ]
    },
    {
      "name": "palm",
      "base": {
        "x": 0.0,
        "y": -0.005,
        "theta": 0.0
      },
      "contacts": [
        {
          "position": 0.0,
          "side": "left",
          "surface_offset": 0.0,
          "normal_tilt": 0.1,
          "kappa_f": 0.0,
          "kappa_o": 0.0,
          "kappa_o_from_outline": true,
          "surface_stiffness": {
            "x": 500.0,
            "y": 400.0,
            "zeta": 10.0,
            "xy": 0.0,
            "x_zeta": 1.5,
            "y_zeta": 0.0
          },
          "normal_force": 1.0
        }
      ],
      "joints": []
    }
  ]
}
)";

Grasp canonicalGrasp()
{
    Grasp g;
    g.name = "canonical";
    g.objectPose = {0.0, 0.02, 0.0};
    g.objectShape.kind = OutlineKind::Stadium;
    g.objectShape.radius = 0.01;
    g.objectShape.length = 0.02;
    Finger right;
    right.name = "right";
    right.base = {0.01, 0.0, 0.0};
    Joint j = makeJoint(JointType::Revolute, std::numbers::pi / 4.0, 0.03);
    Contact c = makeContact(0.015, Side::Left, 100.0, 200.0);
    c.surfaceOffset = 0.005;
    c.surfaceStiffness = Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal();
    c.normalForce = 2.0;
    j.link.contacts.push_back(c);
    right.joints.push_back(j);
    g.fingers.push_back(right);
    Finger palm;
    palm.name = "palm";
    palm.base = {0.0, -0.005, 0.0};
    Contact p = makeContact(0.0, Side::Left, 100.0, 0.0);
    p.surfaceOffset = 0.0;
    p.normalTilt = 0.1;
    p.kappaObject = 0.0; // the stadium's flat side, where it follows the outline
    p.kappaObjectFromOutline = true;
    p.surfaceStiffness << 500.0, 0.0, 1.5, //
        0.0, 400.0, 0.0,                   //
        1.5, 0.0, 10.0;
    p.normalForce = 1.0;
    palm.baseContacts.push_back(p);
    g.fingers.push_back(palm);
    return g;
}

TEST(ProjectFile, SerializerWritesTheCanonicalText)
{
    EXPECT_EQ(serializeProject(canonicalGrasp()), canonicalText);
}

TEST(ProjectFile, CanonicalTextParsesToItsGraspAndReserializesByteForByte)
{
    const Grasp g = parsed(canonicalText);
    EXPECT_EQ(g, canonicalGrasp());
    EXPECT_EQ(serializeProject(g), canonicalText);
}

TEST(ProjectFile, DiagonalSurfaceStiffnessIsWrittenWithoutOffDiagonals)
{
    Grasp g = test::paperExample();
    EXPECT_EQ(serializeProject(g).find("\"xy\""), std::string::npos);
    g.fingers[0].joints[0].link.contacts[0].surfaceStiffness(1, 2) = 3.0;
    g.fingers[0].joints[0].link.contacts[0].surfaceStiffness(2, 1) = 3.0;
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"xy\": 0.0,"), std::string::npos);
    EXPECT_NE(text.find("\"x_zeta\": 0.0,"), std::string::npos);
    EXPECT_NE(text.find("\"y_zeta\": 3.0"), std::string::npos);
    EXPECT_EQ(parsed(text), g);
}

TEST(ProjectFile, InvalidUtf8InANameIsReplacedNotThrownOnSave)
{
    Grasp g = test::paperExample();
    g.name = "bad \xff byte";
    std::string text;
    ASSERT_NO_THROW(text = serializeProject(g));
    EXPECT_EQ(parsed(text).name, "bad \xef\xbf\xbd byte"); // U+FFFD
}

TEST(ProjectFile, ExampleProjectsLoadAndAreCanonical)
{
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(sourcePath("projects"))) {
        if (!entry.path().string().ends_with(".grasp.json")) {
            continue;
        }
        SCOPED_TRACE(entry.path().string());
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const LoadResult r = parseProject(text);
        ASSERT_TRUE(r.ok()) << r.error.message;
        EXPECT_EQ(serializeProject(*r.grasp), text) << "not in canonical form: load and save it once";
        EXPECT_TRUE(r.notes.empty()) << r.notes.front(); // every kappa_o that follows the outline is its value
        ++count;
    }
    EXPECT_GE(count, 1);
}

TEST(ProjectFile, ExampleInTheFormatDocumentLoads)
{
    std::ifstream in(sourcePath("docs/file-format.md"));
    const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t start = doc.find("```json\n");
    ASSERT_NE(start, std::string::npos);
    const std::size_t end = doc.find("```", start + 8);
    ASSERT_NE(end, std::string::npos);
    const Grasp g = parsed(doc.substr(start + 8, end - start - 8));
    ASSERT_EQ(g.fingers.size(), 1u);
    EXPECT_EQ(g.objectShape.kind, OutlineKind::Stadium);
    EXPECT_EQ(g.fingers[0].joints.size(), 2u);
}

// ---------------------------------------------------------------------------------------------
// What the reader accepts

/// The smallest useful file: every optional key left out, integers for numbers.
const char* const minimalText = R"({
  "format": "prehensile-grasp", "version": 1,
  "object": {"pose": {"x": 0, "y": 0.02, "theta": 0}},
  "fingers": [
    {"base": {"x": 1, "y": 0, "theta": 0},
     "joints": [{"type": "prismatic", "q0": 0, "stiffness": 800, "length": 0,
                 "contacts": [{"position": 0, "side": "right", "surface_offset": 0, "kappa_f": 0, "kappa_o": 100,
                               "surface_stiffness": {"x": 500, "y": 500, "zeta": 10}, "normal_force": 2}]}]},
    {"base": {"x": -1, "y": 0, "theta": 0}}
  ]
})";

TEST(ProjectFile, OptionalKeysTakeTheirDefaults)
{
    const Grasp g = parsed(minimalText);
    ASSERT_EQ(g.fingers.size(), 2u);
    EXPECT_EQ(g.name, "");
    EXPECT_EQ(g.description, "");
    EXPECT_EQ(g.objectShape, ObjectShape{});
    EXPECT_EQ(g.fingers[0].name, "");
    EXPECT_TRUE(g.fingers[0].baseContacts.empty());
    const Joint& j = g.fingers[0].joints.at(0);
    EXPECT_EQ(j.type, JointType::Prismatic);
    EXPECT_EQ(j.offsetAngle, 0.0);
    EXPECT_EQ(j.link.thickness, 0.0);
    const Contact& c = j.link.contacts.at(0);
    EXPECT_EQ(c.side, Side::Right);
    EXPECT_EQ(c.normalTilt, 0.0);
    EXPECT_FALSE(c.kappaObjectFromOutline);
    EXPECT_EQ(c.surfaceStiffness, Eigen::Matrix3d(Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal()));
    EXPECT_TRUE(g.fingers[1].joints.empty());
    EXPECT_TRUE(g.fingers[1].baseContacts.empty());
}

TEST(ProjectFile, IntegersAreReadAsNumbers)
{
    const Grasp g = parsed(minimalText);
    EXPECT_EQ(g.fingers[0].base.x, 1.0);
    EXPECT_EQ(g.fingers[1].base.x, -1.0);
    EXPECT_EQ(g.fingers[0].joints[0].stiffness, 800.0);
}

TEST(ProjectFile, KeyOrderInTheFileDoesNotMatter)
{
    const Grasp reordered = parsed(R"({
      "fingers": [{"joints": [{"contacts": [{"normal_force": 2, "surface_stiffness": {"zeta": 10, "y": 500, "x": 500},
                                             "kappa_o": 100, "kappa_f": 0, "surface_offset": 0, "side": "right",
                                             "position": 0}],
                               "length": 0, "stiffness": 800, "q0": 0, "type": "prismatic"}],
                   "base": {"theta": 0, "y": 0, "x": 1}},
                  {"base": {"x": -1, "y": 0, "theta": 0}}],
      "object": {"pose": {"theta": 0, "y": 0.02, "x": 0}},
      "version": 1, "format": "prehensile-grasp"})");
    EXPECT_EQ(reordered, parsed(minimalText));
}

TEST(ProjectFile, DegenerateGraspsStillLoad)
{
    Grasp g = test::paperExample();
    g.fingers[0].joints[0].link.contacts[0].kappaObject = -200.0; // kappa_o + kappa_f = 0
    EXPECT_EQ(parsed(serializeProject(g)), g);

    Grasp untouched = test::paperExample();
    for (Finger& f : untouched.fingers) {
        for (Joint& j : f.joints) {
            j.link.contacts.clear();
        }
    }
    EXPECT_EQ(parsed(serializeProject(untouched)), untouched);
}

TEST(ProjectFile, ByteOrderMarkIsSkipped)
{
    EXPECT_EQ(parsed("\xef\xbb\xbf" + std::string(minimalText)), parsed(minimalText));
}

// ---------------------------------------------------------------------------------------------
// Bad files: one file each in tests/data/bad/, each with its exact message

struct BadFile {
    const char* file;
    const char* path;
    const char* message;
};

const std::vector<BadFile> badFiles = {
    {"syntax-missing-comma.json", "", "line 4, column 10: JSON syntax error: unexpected string literal; expected '}'"},
    {"syntax-trailing-comma.json", "",
     "line 37, column 13: JSON syntax error: unexpected '}'; expected string literal"},
    {"syntax-trailing-text.json", "", "line 44, column 1: JSON syntax error: invalid literal; expected end of input"},
    {"empty.json", "", "the file is empty (expected a JSON object)"},
    {"not-an-object.json", "", "expected a JSON object at the top level, got an array"},
    {"too-deep.json", "", "JSON nested deeper than 64 levels"},
    {"duplicate-key.json", "fingers[0].joints[0].q0", "fingers[0].joints[0].q0: duplicate key"},
    {"missing-format.json", "", "missing required key \"format\""},
    {"wrong-format.json", "format", "format: expected \"prehensile-grasp\", got string \"some-other-tool\""},
    {"version-too-new.json", "version", "version: unsupported format version 10 (this build reads versions 1 to 9)"},
    {"version-zero.json", "version", "version: unsupported format version 0 (this build reads versions 1 to 9)"},
    {"version-not-integer.json", "version", "version: expected a whole number, got 1.5"},
    {"unknown-key-typo.json", "fingers[0].joints[0].stifness",
     "fingers[0].joints[0].stifness: unknown key (did you mean \"stiffness\"?)"},
    {"unknown-key.json", "author",
     "author: unknown key (allowed keys: \"format\", \"version\", \"name\", \"description\", \"object\", "
     "\"gravity\", \"fingers\", \"palm\", \"synergies\")"},
    {"pose-typo.json", "object.pose.z", "object.pose.z: unknown key (allowed keys: \"x\", \"y\", \"theta\")"},
    {"missing-key.json", "fingers[0].joints[0]", "fingers[0].joints[0]: missing required key \"stiffness\""},
    {"missing-object.json", "", "missing required key \"object\""},
    {"missing-base.json", "fingers[0]", "fingers[0]: missing required key \"base\""},
    {"sp-missing-diagonal.json", "fingers[0].joints[0].contacts[0].surface_stiffness",
     "fingers[0].joints[0].contacts[0].surface_stiffness: missing required key \"zeta\""},
    {"wrong-type.json", "fingers[0].joints[0].q0", "fingers[0].joints[0].q0: expected a number, got string \"abc\""},
    {"null-number.json", "fingers[0].joints[0].contacts[0].kappa_o",
     "fingers[0].joints[0].contacts[0].kappa_o: expected a number, got null"},
    {"boolean-number.json", "fingers[0].joints[0].contacts[0].position",
     "fingers[0].joints[0].contacts[0].position: expected a number, got true"},
    {"name-not-string.json", "name", "name: expected a string, got 42"},
    {"fingers-not-array.json", "fingers", "fingers: expected an array, got an object"},
    {"non-finite-number.json", "fingers[0].joints[0].stiffness",
     "fingers[0].joints[0].stiffness: expected a finite number, got 1e999, which is beyond the range of a double"},
    {"negative-stiffness.json", "fingers[1].joints[0].stiffness",
     "fingers[1].joints[0].stiffness: expected a positive number, got -3"},
    {"non-pressing-force.json", "fingers[0].joints[0].contacts[0].normal_force",
     "fingers[0].joints[0].contacts[0].normal_force: the normal force must press (> 0 N), got -1.5 N"},
    {"negative-surface-offset.json", "fingers[0].joints[0].contacts[0].surface_offset",
     "fingers[0].joints[0].contacts[0].surface_offset: expected a number >= 0 m, got -0.005"},
    {"sp-not-positive-definite.json", "fingers[0].joints[0].contacts[0].surface_stiffness",
     "fingers[0].joints[0].contacts[0].surface_stiffness: S_p must be positive definite, but its zeta stiffness is 0 "
     "Nm/rad: every axis needs a stiffness > 0 (x and y in N/m, zeta in Nm/rad)"},
    {"bad-side.json", "fingers[0].joints[0].contacts[0].side",
     "fingers[0].joints[0].contacts[0].side: expected \"left\" or \"right\", got \"up\""},
    {"bad-joint-type.json", "fingers[0].joints[0].type",
     "fingers[0].joints[0].type: expected \"revolute\" or \"prismatic\", got \"hinge\""},
    {"no-fingers.json", "fingers", "fingers: a grasp needs at least one finger"},
    {"too-many-fingers.json", "fingers", "fingers: at most 16 fingers, got 17"},
    {"too-many-joints.json", "fingers[0].joints", "fingers[0].joints: at most 10 joints per finger, got 11"},
    {"too-many-contacts.json", "fingers[0].joints[0].contacts",
     "fingers[0].joints[0].contacts: at most 8 contacts per link, got 9"},
    {"too-many-palm-contacts.json", "fingers[0].contacts", "fingers[0].contacts: at most 8 contacts on a base, got 9"},
    {"bad-outline-kind.json", "object.outline.kind",
     "object.outline.kind: expected \"none\", \"circle\", \"ellipse\", \"stadium\", \"rounded_polygon\" or "
     "\"path\", got \"square\""},
    {"outline-missing-kind.json", "object.outline", "object.outline: missing required key \"kind\""},
    {"outline-key-of-other-kind.json", "object.outline.semi_axis_x",
     "object.outline.semi_axis_x: unknown key (allowed keys for kind \"circle\": \"kind\", \"placement\", "
     "\"radius\")"},
    {"outline-zero-radius.json", "object.outline.radius", "object.outline.radius: expected a positive number, got 0"},
    {"polygon-two-vertices.json", "object.outline.vertices",
     "object.outline.vertices: a rounded polygon needs 3 to 256 vertices, got 2"},
    {"polygon-bad-vertex.json", "object.outline.vertices[1]",
     "object.outline.vertices[1]: expected a point [x, y], got an array of 3 values"},
    {"polygon-no-area.json", "object.outline.vertices",
     "object.outline.vertices: the vertices enclose no area (they lie on one line)"},
};

std::string badFilePath(const std::string& name)
{
    return sourcePath("tests/data/bad/" + name);
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ProjectFileBadFiles, EachIsRejectedWithItsMessage)
{
    for (const BadFile& bad : badFiles) {
        SCOPED_TRACE(bad.file);
        ASSERT_TRUE(std::filesystem::is_regular_file(badFilePath(bad.file)));
        const LoadResult r = loadProjectFile(badFilePath(bad.file));
        EXPECT_FALSE(r.grasp.has_value()); // never half-loaded
        // The file's message, after the file's name (the CLI and the editor show it as it is).
        EXPECT_EQ(r.error.message, badFilePath(bad.file) + ": " + bad.message);
        EXPECT_EQ(parseProject(readText(badFilePath(bad.file))).error.message, bad.message);
        EXPECT_EQ(r.error.path, bad.path);
    }
}

TEST(ProjectFileBadFiles, EveryFileInTheFolderIsInTheTable)
{
    std::set<std::string> listed;
    for (const BadFile& bad : badFiles) {
        EXPECT_TRUE(listed.insert(bad.file).second) << "listed twice: " << bad.file;
    }
    for (const auto& entry : std::filesystem::directory_iterator(sourcePath("tests/data/bad"))) {
        EXPECT_TRUE(listed.contains(entry.path().filename().string()))
            << entry.path() << " has no expected message in the table";
    }
}

TEST(ProjectFileBadFiles, MessageStartsWithThePathOfTheField)
{
    for (const BadFile& bad : badFiles) {
        const std::string path = bad.path;
        if (!path.empty()) {
            EXPECT_EQ(std::string(bad.message).rfind(path + ": ", 0), 0u) << bad.file;
        }
    }
}

TEST(ProjectFileBadFiles, HugeVersionNumbersAreUnsupportedNotWrapped)
{
    const std::string text = R"({"format": "prehensile-grasp", "version": 18446744073709551615})";
    EXPECT_EQ(parseProject(text).error.message,
              "version: unsupported format version 18446744073709551615 (this build reads versions 1 to 9)");
    EXPECT_EQ(parseProject(R"({"format": "prehensile-grasp", "version": -4294967295})").error.message,
              "version: unsupported format version -4294967295 (this build reads versions 1 to 9)");
}

TEST(ProjectFileBadFiles, SyntaxErrorColumnsCountCharactersNotBytes)
{
    // Two two-byte characters before the error: byte column 18, character column 16.
    const LoadResult r = parseProject("{\"name\": \"\xc3\xbc\xc3\xbc\", x}");
    EXPECT_EQ(r.error.message.rfind("line 1, column 16: JSON syntax error: ", 0), 0u) << r.error.message;
}

TEST(ProjectFileBadFiles, OverflowInAnArrayNamesTheElement)
{
    const std::string text = R"({"format": "prehensile-grasp", "version": 1,
        "object": {"pose": {"x": 0, "y": 0, "theta": 0},
                   "outline": {"kind": "rounded_polygon", "radius": 0, "vertices": [[0, 0], [1, 0], [-1e400, 1]]}}})";
    EXPECT_EQ(parseProject(text).error.message,
              "object.outline.vertices[2][0]: expected a finite number, got -1e400, which is beyond the range of a "
              "double");
}

TEST(ProjectFileBadFiles, LongOverflowingLiteralIsShownByItsStart)
{
    const std::string text =
        R"({"format": "prehensile-grasp", "version": 1, "object": {"pose": {"x": 1)" + std::string(400, '0') + "}}}";
    EXPECT_EQ(parseProject(text).error.message, "object.pose.x: expected a finite number, got 1" +
                                                    std::string(39, '0') +
                                                    "..., which is beyond the range of a double");
}

TEST(ProjectFileBadFiles, UnusualKeysAreQuotedInPaths)
{
    const std::string head =
        R"({"format": "prehensile-grasp", "version": 1, "object": {"pose": {"x": 0, "y": 0, "theta": 0}, )";
    // An escaped NUL must not cut the message short.
    EXPECT_EQ(
        parseProject(head + R"("\u0000": 1}})").error.message,
        R"(object["\u0000"]: unknown key (allowed keys: "pose", "outline", "mass", "centre_of_mass", "external_wrench"))");
    EXPECT_EQ(parseProject(head + R"("out line": 1}})").error.message,
              R"(object["out line"]: unknown key (did you mean "outline"?))");
    EXPECT_EQ(parseProject(head + "\"" + std::string(100, 'k') + "\": 1}}").error.message,
              "object[\"" + std::string(40, 'k') +
                  "...\"]: unknown key (allowed keys: \"pose\", \"outline\", \"mass\", \"centre_of_mass\", "
                  "\"external_wrench\")");
}

// ---------------------------------------------------------------------------------------------
// Hostile input: bounded, never a crash

TEST(ProjectFileHostile, DeepNestingIsRejectedWithoutRecursion)
{
    const std::size_t depth = maxProjectFileBytes / 2 - 10;
    const std::string closed = std::string(depth, '[') + std::string(depth, ']');
    EXPECT_EQ(parseProject(closed).error.message, "JSON nested deeper than 64 levels");
    const std::string open = "{\"a\": " + std::string(maxProjectFileBytes - 10, '[');
    EXPECT_EQ(parseProject(open).error.message, "JSON nested deeper than 64 levels");
    std::string objects;
    for (int i = 0; i < 100000; ++i) {
        objects += "{\"a\":";
    }
    EXPECT_EQ(parseProject(objects).error.message, "JSON nested deeper than 64 levels");
}

TEST(ProjectFileHostile, WideObjectIsReadInLinearTime)
{
    // 200 000 distinct keys: quadratic duplicate checks would take minutes.
    std::string text = R"({"format": "prehensile-grasp", "version": 1, "object": {"pose": {)";
    for (int i = 0; i < 200000; ++i) {
        text += "\"k" + std::to_string(i) + "\": 0, ";
    }
    text += "\"x\": 0}}}";
    const auto start = std::chrono::steady_clock::now();
    const LoadResult r = parseProject(text);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.error.message, "object.pose.k0: unknown key (allowed keys: \"x\", \"y\", \"theta\")");
    EXPECT_LT(seconds, 30.0);
}

TEST(ProjectFileHostile, TextOverTheSizeLimitIsRejectedBeforeParsing)
{
    const std::string text(maxProjectFileBytes + 1, '[');
    EXPECT_EQ(parseProject(text).error.message,
              "the file is too large (4194305 bytes, a project file has at most 4194304)");
}

TEST(ProjectFileHostile, HugeArraysAreCountedBeforeTheyAreRead)
{
    std::string text = R"({"format": "prehensile-grasp", "version": 1, "object": {"pose": {"x": 0, "y": 0, "theta": 0}},
                           "fingers": [)";
    for (int i = 0; i < 100000; ++i) {
        text += i == 0 ? "1" : ",1";
    }
    text += "]}";
    EXPECT_EQ(parseProject(text).error.message, "fingers: at most 16 fingers, got 100000");
}

TEST(ProjectFileHostile, LongStringsAreShortenedInMessages)
{
    const std::string text =
        R"({"format": "prehensile-grasp", "version": 1, "object": {"pose": {"x": ")" + std::string(1000, 'a') + "\"}}}";
    EXPECT_EQ(parseProject(text).error.message,
              "object.pose.x: expected a number, got string \"" + std::string(40, 'a') + "...\"");
}

// ---------------------------------------------------------------------------------------------
// loadProjectFile

TEST(ProjectFileLoad, MissingFileNamesThePath)
{
    const TempDir dir;
    const std::string path = dir.path() + "/x.json";
    const LoadResult r = loadProjectFile(path);
    EXPECT_FALSE(r.grasp.has_value());
    EXPECT_EQ(r.error.message, "cannot open \"" + path + "\": No such file or directory");
    EXPECT_EQ(r.error.path, "");
}

TEST(ProjectFileLoad, DirectoryIsRejected)
{
    const TempDir dir;
    const LoadResult r = loadProjectFile(dir.path());
    EXPECT_FALSE(r.grasp.has_value());
    EXPECT_EQ(r.error.message, "cannot open \"" + dir.path() + "\": Is a directory");
}

TEST(ProjectFileLoad, UnreachableFileNamesThePath)
{
    // A path through a regular file cannot be opened by anyone, root included (unlike a file
    // without read permission), so the test runs the same everywhere.
    const TempDir dir;
    const std::string path = dir.file("plain.json", minimalText) + "/inner.grasp.json";
    EXPECT_EQ(loadProjectFile(path).error.message, "cannot open \"" + path + "\": Not a directory");
}

TEST(ProjectFileLoad, TooLargeFileIsRejectedBeforeReading)
{
    const TempDir dir;
    const std::string path = dir.file("big.json", std::string(maxProjectFileBytes + 1, ' '));
    EXPECT_EQ(loadProjectFile(path).error.message,
              "cannot read \"" + path +
                  "\": the file is too large (4194305 bytes, a project file has at most 4194304)");
}

TEST(ProjectFileLoad, ReadsWhatSerializeWrote)
{
    const TempDir dir;
    const Grasp g = everyFeatureGrasp();
    const LoadResult r = loadProjectFile(dir.file("every.grasp.json", serializeProject(g)));
    ASSERT_TRUE(r.ok()) << r.error.message;
    EXPECT_EQ(*r.grasp, g);
}

// ---------------------------------------------------------------------------------------------
// Versions and the JSON helpers

TEST(ProjectFileMigration, CurrentVersionPassesThroughUnchanged)
{
    const Json document = Json::parse(serializeProject(everyFeatureGrasp()));
    EXPECT_EQ(projectFormatVersionOf(document), projectFormatVersion);
    EXPECT_EQ(migrate(document, projectFormatVersion), document);
    EXPECT_THROW(migrate(document, oldestProjectFormatVersion - 1), std::invalid_argument);
    EXPECT_THROW(migrate(document, projectFormatVersion + 1), std::invalid_argument);
}

TEST(JsonReader, ClosestKeySuggestsOnlyLikelyTypos)
{
    EXPECT_EQ(closestKey("stifness", {"type", "q0", "stiffness", "length"}), "stiffness");
    EXPECT_EQ(closestKey("Stiffness", {"type", "q0", "stiffness", "length"}), "stiffness");
    EXPECT_EQ(closestKey("normalforce", {"position", "normal_force"}), "normal_force");
    EXPECT_EQ(closestKey("z", {"x", "y", "theta"}), "");
    EXPECT_EQ(closestKey("author", {"format", "version", "name"}), "");
}

TEST(JsonDocument, TextPositionIsOneBasedInCharacters)
{
    const std::string text = "ab\n\xc3\xbc"
                             "c\n";
    EXPECT_EQ(textPosition(text, 0).line, 1u);
    EXPECT_EQ(textPosition(text, 0).column, 1u);
    EXPECT_EQ(textPosition(text, 2).column, 3u);
    EXPECT_EQ(textPosition(text, 3).line, 2u);
    EXPECT_EQ(textPosition(text, 3).column, 1u);
    EXPECT_EQ(textPosition(text, 5).column, 2u); // after the two bytes of one character
    EXPECT_EQ(textPosition(text, 100).line, 3u);
}

/// The version line a file is written with, as a pattern.
std::regex currentVersion()
{
    return std::regex("\"version\": " + std::to_string(projectFormatVersion));
}

TEST(ProjectFileVersion2, ClosingDirectionIsReadWrittenAndOptional)
{
    // Version 2 adds joints[].closing_direction (+1 or -1); absent means the default (0).
    std::string text = serializeProject(canonicalGrasp());
    EXPECT_EQ(text.find("closing_direction"), std::string::npos);
    Grasp g = canonicalGrasp();
    g.fingers[0].joints[0].closingDirection = -1;
    text = serializeProject(g);
    EXPECT_NE(text.find("\"closing_direction\": -1"), std::string::npos);
    EXPECT_EQ(parsed(text), g);
    const std::string wrong =
        std::regex_replace(text, std::regex("\"closing_direction\": -1"), "\"closing_direction\": 0.5");
    EXPECT_EQ(
        parseProject(wrong).error.message,
        "fingers[0].joints[0].closing_direction: expected 1 or -1 (the sense of q that closes the joint), got 0.5");
}

/// The grasp an older file (before version 7) of `g` reads as: its pads are profile segments.
Grasp withProfilesFromPads(Grasp g)
{
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            padsToProfile(j.link);
        }
    }
    return g;
}

TEST(ProjectFileVersion2, AVersion1FileReadsAsTheSameGrasp)
{
    // The migration from version 1 changes nothing: the same text as version 1 and as version 2
    // gives the same grasp, every joint with the default closing direction.
    const std::string v2 = serializeProject(canonicalGrasp()); // written as the current version
    const std::string v1 = std::regex_replace(v2, currentVersion(), "\"version\": 1");
    ASSERT_NE(v1, v2);
    const Grasp a = parsed(v1);
    EXPECT_EQ(a, withProfilesFromPads(parsed(v2)));
    EXPECT_EQ(a, withProfilesFromPads(canonicalGrasp()));
    EXPECT_EQ(a.fingers[0].joints[0].closingDirection, 0);
    EXPECT_EQ(serializeProject(a), serializeProject(withProfilesFromPads(canonicalGrasp())));
    // A version 1 file with the new key is refused: version 1 did not have it.
    Grasp g = canonicalGrasp();
    g.fingers[0].joints[0].closingDirection = 1;
    const std::string newKeyInOld = std::regex_replace(serializeProject(g), currentVersion(), "\"version\": 1");
    EXPECT_FALSE(parseProject(newKeyInOld).ok());
}

TEST(ProjectFileVersion3, FrictionIsReadWrittenOnlyWhenSetAndValidated)
{
    // Version 3 adds contacts[].friction (>= 0); absent means frictionless and is not written.
    std::string text = serializeProject(canonicalGrasp());
    EXPECT_EQ(text.find("friction"), std::string::npos);
    Grasp g = canonicalGrasp();
    g.fingers[0].joints[0].link.contacts[0].friction = 0.35;
    g.fingers[1].baseContacts[0].friction = 1.25;
    text = serializeProject(g);
    EXPECT_NE(text.find("\"friction\": 0.35"), std::string::npos);
    EXPECT_NE(text.find("\"friction\": 1.25"), std::string::npos);
    EXPECT_EQ(parsed(text), g);
    const std::string negative = std::regex_replace(text, std::regex("\"friction\": 0.35"), "\"friction\": -0.2");
    EXPECT_EQ(
        parseProject(negative).error.message,
        "fingers[0].joints[0].contacts[0].friction: expected a friction coefficient from 0 (frictionless) to 1000, "
        "got -0.2");
    // Past 1000 the normal vanishes from the cone's edges in rounding: refused, as a value near overflow.
    const std::string huge = std::regex_replace(text, std::regex("\"friction\": 0.35"), "\"friction\": 1e300");
    EXPECT_EQ(
        parseProject(huge).error.message,
        "fingers[0].joints[0].contacts[0].friction: expected a friction coefficient from 0 (frictionless) to 1000, "
        "got 1e+300");
    const std::string top = std::regex_replace(text, std::regex("\"friction\": 0.35"), "\"friction\": 1000");
    EXPECT_TRUE(parseProject(top).ok());
    const std::string word = std::regex_replace(text, std::regex("\"friction\": 0.35"), "\"friction\": \"high\"");
    EXPECT_EQ(parseProject(word).error.path, "fingers[0].joints[0].contacts[0].friction");
}

TEST(ProjectFileVersion3, AVersion2FileReadsAsTheSameGraspAndRefusesFriction)
{
    const std::string v3 = serializeProject(canonicalGrasp());
    const std::string v2 = std::regex_replace(v3, currentVersion(), "\"version\": 2");
    ASSERT_NE(v2, v3);
    EXPECT_EQ(parsed(v2), withProfilesFromPads(canonicalGrasp()));
    EXPECT_EQ(serializeProject(parsed(v2)), serializeProject(withProfilesFromPads(canonicalGrasp())));
    for (const bool palm : {false, true}) {
        Grasp g = canonicalGrasp();
        (palm ? g.fingers[1].baseContacts[0] : g.fingers[0].joints[0].link.contacts[0]).friction = 0.5;
        const std::string newKeyInOld = std::regex_replace(serializeProject(g), currentVersion(), "\"version\": 2");
        const LoadResult r = parseProject(newKeyInOld);
        EXPECT_FALSE(r.ok());
        EXPECT_EQ(r.error.path, palm ? "fingers[1].contacts[0].friction" : "fingers[0].joints[0].contacts[0].friction");
        EXPECT_NE(r.error.message.find("format version 2 has no friction"), std::string::npos) << r.error.message;
    }
}

} // namespace
// ---------------------------------------------------------------------------------------------
// One source of truth for kappa_o: a contact that follows the outline takes its curvature at load

namespace {

/// The paper's grasp on its stadium, the first contact following the outline.
Grasp followingGrasp(double storedKappa, double kappaF)
{
    Grasp g = test::paperExampleWithOutline();
    Contact& c = g.fingers[0].joints[0].link.contacts[0];
    c.kappaObjectFromOutline = true;
    c.kappaObject = storedKappa;
    c.kappaFinger = kappaF;
    return g;
}

double outlineKappaAtFirstContact(const Grasp& g)
{
    for (const ContactOutlinePoint& p : outlineCurvatureAtContacts(g)) {
        if (p.ref.finger == 0 && p.ref.joint == 0 && p.ref.contact == 0) {
            return p.nearest.curvature;
        }
    }
    ADD_FAILURE() << "no contact at fingers[0].joints[0].contacts[0]";
    return 0.0;
}

} // namespace

TEST(ProjectFileOutlineCurvature, AStoredValueThatDiffersIsTakenFromTheOutlineWithANote)
{
    const Grasp file = followingGrasp(90.0, 0.0);
    const double outlineKappa = outlineKappaAtFirstContact(file);
    ASSERT_NEAR(outlineKappa, 100.0, 1e-9); // the stadium's end, radius 10 mm
    const LoadResult r = parseProject(serializeProject(file));
    ASSERT_TRUE(r.ok()) << r.error.message;
    EXPECT_EQ(r.grasp->fingers[0].joints[0].link.contacts[0].kappaObject, outlineKappa);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("fingers[0].joints[0].contacts[0].kappa_o: 90 1/m in the file"), std::string::npos)
        << r.notes[0];
    EXPECT_NE(r.notes[0].find("curvature there is 100 1/m"), std::string::npos) << r.notes[0];
    // What is analysed is the grasp on its outline, not the stored 90.
    Grasp expected = file;
    deriveContactGeometry(expected);
    EXPECT_EQ(*r.grasp, expected);
    EXPECT_EQ(analyze(*r.grasp).eigenvalues, analyze(expected).eigenvalues);
    // Saved and loaded again, nothing more changes.
    const LoadResult again = parseProject(serializeProject(*r.grasp));
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(again.notes.empty());
    EXPECT_EQ(*again.grasp, *r.grasp);
}

TEST(ProjectFileOutlineCurvature, ANoteTellsApartValuesThatAgreeToSixDigits)
{
    const double outlineKappa = outlineKappaAtFirstContact(followingGrasp(0.0, 0.0));
    const LoadResult r = parseProject(serializeProject(followingGrasp(outlineKappa * (1.0 + 1e-9), 0.0)));
    ASSERT_TRUE(r.ok()) << r.error.message;
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_EQ(r.notes[0].find("100 1/m in the file"), std::string::npos) << r.notes[0]; // not "100 ... 100"
    EXPECT_NE(r.notes[0].find("100.0000001 1/m in the file"), std::string::npos) << r.notes[0];
}

TEST(ProjectFileOutlineCurvature, TheAnalysisSeesTheOutlinesValueNotTheStoredOne)
{
    // kappa_o + kappa_f = 150 - 120 > 0 as stored, 100 - 120 < 0 on the outline: the grasp loads
    // (a degenerate grasp still opens) and its analysis names the overlapping surfaces.
    const LoadResult r = parseProject(serializeProject(followingGrasp(150.0, -120.0)));
    ASSERT_TRUE(r.ok()) << r.error.message;
    ASSERT_EQ(r.notes.size(), 1u);
    const Analysis a = analyze(*r.grasp);
    ASSERT_FALSE(a.valid());
    ASSERT_FALSE(a.problems.empty());
    EXPECT_EQ(a.problems.front().path, "fingers[0].joints[0].contacts[0].kappa_o");
    EXPECT_NE(a.problems.front().message.find("100 + -120"), std::string::npos) << a.problems.front().message;
}

} // namespace prehensile
