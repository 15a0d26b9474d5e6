// Every size and count limit of the project loader: at the limit the file loads, one past it the
// file is refused with a message that names the field, the limit and what was found. And the
// largest grasp the limits allow saves to a file that loads back.
#include "LoadPipeline.h"

#include "collision/LayoutFinding.h"
#include "io/JsonDocument.h"
#include "model/Grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace prehensile {
namespace {

Json pose(double x, double y, double theta)
{
    return {{"x", x}, {"y", y}, {"theta", theta}};
}

Json contact()
{
    return {{"position", 0.015},       {"side", "left"},
            {"surface_offset", 0.005}, {"kappa_f", 200.0},
            {"kappa_o", 100.0},        {"surface_stiffness", {{"x", 500.0}, {"y", 500.0}, {"zeta", 10.0}}},
            {"normal_force", 2.0}};
}

Json contacts(int count)
{
    Json array = Json::array();
    for (int i = 0; i < count; ++i) {
        array.push_back(contact());
    }
    return array;
}

Json joint(int contactCount)
{
    return {{"type", "revolute"}, {"q0", 0.5},          {"stiffness", 10.0},
            {"length", 0.03},     {"thickness", 0.008}, {"contacts", contacts(contactCount)}};
}

/// A finger of `joints` joints with `linkContacts` contacts on each link and `palmContacts` on
/// its base.
Json finger(int joints, int linkContacts, int palmContacts)
{
    Json f = {{"name", "finger"}, {"base", pose(0.01, 0.0, 0.0)}, {"contacts", contacts(palmContacts)}};
    f["joints"] = Json::array();
    for (int j = 0; j < joints; ++j) {
        f["joints"].push_back(joint(linkContacts));
    }
    return f;
}

struct Shape {
    int fingers = 1;
    int joints = 2;
    int linkContacts = 1;
    int palmContacts = 0;
    int vertices = 4;
};

Json project(const Shape& shape)
{
    Json outline = {{"kind", "rounded_polygon"}, {"radius", 0.001}, {"vertices", Json::array()}};
    for (int i = 0; i < shape.vertices; ++i) {
        const double angle = 6.283185307179586 * i / shape.vertices;
        outline["vertices"].push_back(Json::array({0.01 * std::cos(angle), 0.01 * std::sin(angle)}));
    }
    Json root = {{"format", "prehensile-grasp"},
                 {"version", 1},
                 {"name", "limits"},
                 {"object", {{"pose", pose(0.0, 0.02, 0.0)}, {"outline", outline}}}};
    root["fingers"] = Json::array();
    for (int i = 0; i < shape.fingers; ++i) {
        root["fingers"].push_back(finger(shape.joints, shape.linkContacts, shape.palmContacts));
    }
    return root;
}

std::string text(const Json& document)
{
    return document.dump();
}

void expectLoads(const std::string& input)
{
    const PipelineOutcome outcome = runLoadPipeline(input);
    EXPECT_TRUE(outcome.load.ok()) << outcome.load.error.message;
    EXPECT_TRUE(outcome.broken.empty()) << (outcome.broken.empty() ? "" : outcome.broken.front());
}

void expectRefused(const std::string& input, const std::string& message)
{
    const PipelineOutcome outcome = runLoadPipeline(input);
    ASSERT_FALSE(outcome.load.ok());
    EXPECT_EQ(outcome.load.error.message, message);
    EXPECT_TRUE(outcome.broken.empty()) << (outcome.broken.empty() ? "" : outcome.broken.front());
}

TEST(HostileFile, AtMostSixteenFingers)
{
    expectLoads(text(project({.fingers = GraspLimits::maxFingers})));
    expectRefused(text(project({.fingers = GraspLimits::maxFingers + 1})), "fingers: at most 16 fingers, got 17");
}

TEST(HostileFile, AtMostTenJointsPerFinger)
{
    expectLoads(text(project({.joints = GraspLimits::maxJoints})));
    expectRefused(text(project({.joints = GraspLimits::maxJoints + 1})),
                  "fingers[0].joints: at most 10 joints per finger, got 11");
}

TEST(HostileFile, AtMostEightContactsPerLinkAndOnAPalm)
{
    expectLoads(text(project({.linkContacts = 8, .palmContacts = 8})));
    expectRefused(text(project({.linkContacts = 9})),
                  "fingers[0].joints[0].contacts: at most 8 contacts per link, got 9");
    expectRefused(text(project({.palmContacts = 9})), "fingers[0].contacts: at most 8 contacts on a base, got 9");
}

TEST(HostileFile, AtMost256OutlineVertices)
{
    expectLoads(text(project({.vertices = 256})));
    expectRefused(text(project({.vertices = 257})), "object.outline.vertices: at most 256 vertices, got 257");
}

TEST(HostileFile, NamesAndDescriptionAreBoundedInBytes)
{
    Json document = project({});
    // 128 two-byte characters are 256 bytes: the limit counts bytes, not characters.
    std::string accented;
    for (int i = 0; i < 128; ++i) {
        accented += "\xc3\xa9";
    }
    document["name"] = accented;
    document["fingers"][0]["name"] = accented;
    document["description"] = std::string(maxDescriptionBytes, 'd');
    expectLoads(text(document));

    Json longName = project({});
    longName["name"] = accented + "x";
    expectRefused(text(longName), "name: expected a string of at most 256 bytes, got one of 257 bytes");
    Json longFinger = project({});
    longFinger["fingers"][0]["name"] = std::string(300, 'f');
    expectRefused(text(longFinger), "fingers[0].name: expected a string of at most 256 bytes, got one of 300 bytes");
    Json longDescription = project({});
    longDescription["description"] = std::string(maxDescriptionBytes + 1, 'd');
    expectRefused(text(longDescription),
                  "description: expected a string of at most 65536 bytes, got one of 65537 bytes");
}

TEST(HostileFile, AtMostFourMebibytes)
{
    std::string padded = text(project({}));
    padded += std::string(maxProjectFileBytes - padded.size(), ' ');
    expectLoads(padded);
    padded += ' ';
    expectRefused(padded, "the file is too large (4194305 bytes, a project file has at most 4194304)");
}

TEST(HostileFile, NestingAtMost64Levels)
{
    // 64 levels in all (the top-level object is the first) reach the key check; 65 do not.
    const auto nested = [](int levels) {
        return R"({"format": "prehensile-grasp", "version": 1, "deep": )" + std::string(levels - 1, '[') +
               std::string(levels - 1, ']') + "}";
    };
    expectRefused(nested(64), "deep: unknown key (allowed keys: \"format\", \"version\", \"name\", \"description\", "
                              "\"object\", \"gravity\", \"fingers\", \"palm\", \"synergies\")");
    expectRefused(nested(65), "JSON nested deeper than 64 levels");
}

TEST(HostileFile, ALayoutBeyondSinglePrecisionIsNotChecked)
{
    Json document = project({});
    document["fingers"][0]["joints"][0]["thickness"] = 1e200;
    const LoadResult loaded = parseProject(text(document));
    ASSERT_TRUE(loaded.ok()) << loaded.error.message;
    const std::vector<LayoutFinding> findings = checkLayout(*loaded.grasp);
    ASSERT_EQ(findings.size(), 1u);
    EXPECT_EQ(findings[0].kind, FindingKind::ChecksSkipped);
    // Nothing is known about this layout: a warning, which fails `check`, not information.
    EXPECT_EQ(findings[0].severity, FindingSeverity::Warning);
    EXPECT_TRUE(checksIncomplete(findings));
    EXPECT_FALSE(hasErrors(findings));
    EXPECT_EQ(findings[0].message.rfind("layout: the parts reach up to 1e+200 m from the base, more than the 100 m", 0),
              0u)
        << findings[0].message;
}

TEST(HostileFile, TheLargestGraspSavesToAFileThatLoads)
{
    // Every count at its limit, every string at its limit in characters that are escaped six
    // bytes each, every number with 17 significant digits.
    Json document = project({.fingers = GraspLimits::maxFingers,
                             .joints = GraspLimits::maxJoints,
                             .linkContacts = GraspLimits::maxContactsPerLink,
                             .palmContacts = GraspLimits::maxContactsPerLink,
                             .vertices = static_cast<int>(maxOutlineVertices)});
    document["name"] = std::string(maxNameBytes, '\x01');
    document["description"] = std::string(maxDescriptionBytes, '\x01');
    for (Json& f : document["fingers"]) {
        f["name"] = std::string(maxNameBytes, '\x01');
    }
    const std::function<void(Json&)> lengthen = [&](Json& value) {
        if (value.is_number_float()) {
            value = value.get<double>() * (1.0 + 1.2345678901234567e-13);
        } else if (value.is_structured()) {
            for (Json& child : value) {
                lengthen(child);
            }
        }
    };
    lengthen(document["fingers"]);
    const LoadResult loaded = parseProject(text(document));
    ASSERT_TRUE(loaded.ok()) << loaded.error.message;
    const std::string saved = serializeProject(*loaded.grasp);
    EXPECT_LT(saved.size(), maxProjectFileBytes / 2);
    const LoadResult reloaded = parseProject(saved);
    ASSERT_TRUE(reloaded.ok()) << reloaded.error.message;
    EXPECT_EQ(*reloaded.grasp, *loaded.grasp);
}

} // namespace
} // namespace prehensile
