// Link profiles: where a contact lies and what follows from it (geometry/ContactGeometry.h), the
// file keys of version 7 and the migration of every shipped example, contacts made and broken by
// closing, and the layout rule for what lies beyond a link's ends.
#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "geometry/ContactGeometry.h"
#include "geometry/Kinematics.h"
#include "io/AnalysisJson.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "model/Validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

namespace prehensile {
namespace {

std::string sourcePath(const std::string& relative)
{
    return std::string(PREHENSILE_SOURCE_DIR) + "/" + relative;
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> grasps(const std::string& folder)
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(sourcePath(folder))) {
        const std::string name = entry.path().filename().string();
        if (name.ends_with(".grasp.json")) {
            names.push_back(name);
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> exampleNames()
{
    return grasps("projects");
}

/// A link 60 mm long and 10 mm thick with a convex fingertip segment and a flat one on the right.
Link profiledLink()
{
    Link link;
    link.length = 0.06;
    link.thickness = 0.01;
    link.surface.surfaceStiffness = Eigen::Vector3d(800.0, 600.0, 12.0).asDiagonal();
    link.surface.friction = 0.4;
    link.surface.model = ContactModel::Rolling;
    ProfileSegment tip;
    tip.side = Side::Left;
    tip.position = 0.05;
    tip.surfaceOffset = 0.008;
    tip.normalTilt = 0.1;
    tip.kappaFinger = 100.0;
    tip.halfLength = 0.006;
    ProfileSegment flat;
    flat.side = Side::Right;
    flat.position = 0.02;
    flat.surfaceOffset = 0.005;
    flat.kappaFinger = 0.0;
    flat.halfLength = 0.01;
    SurfaceMaterial soft;
    soft.surfaceStiffness = Eigen::Vector3d(100.0, 100.0, 1.0).asDiagonal();
    flat.material = soft;
    link.profile = {tip, flat};
    return link;
}

TEST(ContactGeometry, AtTheMidpointOfASegmentAContactIsTheSegmentBitForBit)
{
    const Link link = profiledLink();
    Contact like;
    like.normalForce = 2.0;
    like.kappaObject = 30.0;
    const Contact c = contactOn(link, 0, Side::Right, 0.0, like);
    EXPECT_EQ(c.side, Side::Left); // the segment's side, whatever the caller said
    EXPECT_EQ(c.position, 0.05);
    EXPECT_EQ(c.surfaceOffset, 0.008);
    EXPECT_EQ(c.normalTilt, 0.1);
    EXPECT_EQ(c.kappaFinger, 100.0);
    EXPECT_EQ(c.surfaceStiffness, link.surface.surfaceStiffness); // the link's surface: no material of its own
    EXPECT_EQ(c.friction, 0.4);
    EXPECT_EQ(c.model, ContactModel::Rolling);
    EXPECT_EQ(c.normalForce, 2.0); // forces and kappa_o are the contact's own
    EXPECT_EQ(c.kappaObject, 30.0);
    // The second segment has its own material.
    EXPECT_EQ(contactOn(link, 1, Side::Left, 0.0).surfaceStiffness, link.profile[1].material->surfaceStiffness);
}

TEST(ContactGeometry, AlongAnArcTheContactIsOnTheCircleWithItsNormalRadial)
{
    // Closed form: the segment's circle has its centre 1/kappa_f behind the midpoint, along -n; a
    // contact at arc s lies on that circle, its normal radial, turned by kappa_f s from the
    // midpoint's. Tolerance 1e-15 m and 1e-13 rad: a few roundings of numbers of 0.05 m and 1 rad.
    const Link link = profiledLink();
    const ProfileSegment& tip = link.profile[0];
    const Transform2 mid = contactFrameOnLink(contactOn(link, 0, Side::Left, 0.0));
    const Eigen::Vector2d n0 = mid.topLeftCorner<2, 1>();
    const Eigen::Vector2d centre = mid.topRightCorner<2, 1>() - n0 / tip.kappaFinger;
    for (const double s : {-0.006, -0.002, 0.0015, 0.006}) {
        const Contact c = contactOn(link, 0, Side::Left, s);
        const Transform2 lf = contactFrameOnLink(c);
        const Eigen::Vector2d p = lf.topRightCorner<2, 1>();
        const Eigen::Vector2d n = lf.topLeftCorner<2, 1>();
        EXPECT_NEAR((p - centre).norm(), 1.0 / tip.kappaFinger, 1e-15) << s;
        EXPECT_NEAR((n - (p - centre) * tip.kappaFinger).norm(), 0.0, 1e-13) << s;
        // s > 0 runs away from the joint: the angle turned is kappa_f s, towards the link's end.
        const double turned = std::atan2(n0.x() * n.y() - n0.y() * n.x(), n0.dot(n));
        EXPECT_NEAR(turned, -tip.kappaFinger * s, 1e-13) << s; // a left segment: away from the joint is clockwise
        EXPECT_EQ(c.kappaFinger, tip.kappaFinger);
    }
    EXPECT_GT(contactOn(link, 0, Side::Left, 0.003).position, contactOn(link, 0, Side::Left, -0.003).position);
}

TEST(ContactGeometry, OnABoxFaceTheContactIsFlatAtHalfTheThickness)
{
    const Link link = profiledLink();
    const Contact c = contactOn(link, -1, Side::Right, 0.035);
    EXPECT_EQ(c.on, ContactPlace::BoxFace);
    EXPECT_EQ(c.position, 0.035);
    EXPECT_EQ(c.side, Side::Right);
    EXPECT_EQ(c.surfaceOffset, 0.005);
    EXPECT_EQ(c.normalTilt, 0.0);
    EXPECT_EQ(c.kappaFinger, 0.0);
    EXPECT_EQ(c.friction, 0.4);
    // The face's pad parameter and back.
    EXPECT_NEAR(arcOfPadParameter(link, c, padParameter(link, c)), 0.035, 1e-17);
}

TEST(ContactGeometry, DeriveTakesTheElementsValuesAndLeavesPinnedContactsAlone)
{
    Grasp g;
    Finger f;
    Joint j;
    j.link = profiledLink();
    Contact onTip = contactOn(j.link, 0, Side::Left, 0.002);
    onTip.normalForce = 1.0;
    onTip.position = 0.0; // stale values, as a hand-edited file might have
    onTip.friction = 0.0;
    Contact pinned;
    pinned.position = 0.03;
    pinned.surfaceOffset = 0.004;
    pinned.normalForce = 1.0;
    j.link.contacts = {onTip, pinned};
    f.joints.push_back(j);
    g.fingers.push_back(f);
    std::vector<DerivedChange> changes;
    EXPECT_TRUE(deriveContactGeometry(g, &changes));
    const Link& link = g.fingers[0].joints[0].link;
    EXPECT_EQ(link.contacts[0], contactOn(link, 0, Side::Left, 0.002, onTip));
    EXPECT_EQ(link.contacts[1], pinned);
    ASSERT_EQ(changes.size(), 2u);
    EXPECT_EQ(changes[0].field, "position");
    EXPECT_EQ(changes[1].field, "friction");
    EXPECT_FALSE(deriveContactGeometry(g)); // nothing left to change
}

TEST(ContactGeometry, AValueSetByHandStopsFollowing)
{
    const Link link = profiledLink();
    Contact before = contactOn(link, 0, Side::Left, 0.0);
    before.kappaObjectFromOutline = true;
    Contact after = before;
    after.position += 0.001; // a geometry value set by hand pins the contact where it is
    keepHandEdits(before, after);
    EXPECT_TRUE(after.pinned());
    EXPECT_EQ(after.position, before.position + 0.001);
    EXPECT_TRUE(after.kappaObjectFromOutline);
    after = before;
    after.kappaObject = 12.0; // kappa_o set by hand stops following the outline
    keepHandEdits(before, after);
    EXPECT_FALSE(after.kappaObjectFromOutline);
    EXPECT_FALSE(after.pinned());
    after = before;
    after.arc = 0.003; // moving along its element is not an edit of a derived value
    after.position = contactOn(link, 0, Side::Left, 0.003).position;
    keepHandEdits(before, after);
    EXPECT_FALSE(after.pinned());
    after = before;
    after.normalForce = 3.0; // forces never follow anything
    keepHandEdits(before, after);
    EXPECT_EQ(after.on, ContactPlace::Segment);
    after = before;
    setByHand(after, ContactValue::Material);
    EXPECT_TRUE(after.pinned());
}

// ---------------------------------------------------------------------------------------------
// File format version 7

Grasp profiledGrasp()
{
    Grasp g;
    g.name = "profiles";
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.02;
    Finger f;
    f.base = {0.0, -0.05, 0.0};
    Joint j;
    j.stiffness = 2.0;
    j.link = profiledLink();
    Contact tip = contactOn(j.link, 0, Side::Left, 0.001);
    tip.normalForce = 1.5;
    tip.kappaObject = 50.0;
    Contact face = contactOn(j.link, -1, Side::Right, 0.04);
    face.normalForce = 1.0;
    face.kappaObject = 50.0;
    face.kappaObjectFromOutline = true;
    j.link.contacts = {tip, face};
    f.joints.push_back(j);
    g.fingers.push_back(f);
    deriveContactGeometry(g);
    return g;
}

TEST(ProfileFile, ProfilesMaterialsAndWhereContactsLieRoundTripExactly)
{
    const Grasp g = profiledGrasp();
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"profile\""), std::string::npos);
    EXPECT_NE(text.find("\"on\": \"segment\""), std::string::npos);
    EXPECT_NE(text.find("\"on\": \"face\""), std::string::npos);
    const LoadResult r = parseProject(text);
    ASSERT_TRUE(r.ok()) << r.error.message;
    EXPECT_TRUE(r.notes.empty()) << r.notes.front();
    EXPECT_EQ(*r.grasp, g);
    EXPECT_EQ(serializeProject(*r.grasp), text);
}

TEST(ProfileFile, TheLoaderDerivesWhatTheFileWritesForReaders)
{
    std::string text = serializeProject(profiledGrasp());
    // A stale position written for a contact on a segment: the segment's value is used, and said.
    const std::string key = "\"on\": \"segment\"";
    const std::size_t at = text.find("\"position\"", text.find(key));
    text.replace(at, text.find(',', at) - at, "\"position\": 0.5");
    const LoadResult r = parseProject(text);
    ASSERT_TRUE(r.ok()) << r.error.message;
    EXPECT_EQ(*r.grasp, profiledGrasp());
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("fingers[0].joints[0].contacts[0].position: 0.5 in the file, but the profile element"),
              std::string::npos)
        << r.notes[0];
}

struct BadProfile {
    const char* from;
    const char* to;
    const char* message;
};

TEST(ProfileFile, BadProfilesAreNamedWithTheirValues)
{
    const std::string text = serializeProject(profiledGrasp());
    const BadProfile cases[] = {
        {"\"half_length\": 0.006", "\"half_length\": 0.0",
         "fingers[0].joints[0].profile[0].half_length: expected a positive arc length (m, on each side of the "
         "midpoint), got 0"},
        {"\"half_length\": 0.006", "\"half_length\": 0.02",
         "fingers[0].joints[0].profile[0].half_length: an arc of kappa_f = 100 1/m turns at most a quarter turn each "
         "side: expected at most 0.015708 m, got 0.02 m"},
        {"\"segment\": 0", "\"segment\": 5",
         "fingers[0].joints[0].contacts[0].segment: expected a segment of the link's profile (0 to 1), got 5"},
        {"\"s\": 0.001", "\"s\": 0.009",
         "fingers[0].joints[0].contacts[0].s: expected an arc length from -0.006 to 0.006 m along segment 0 (its "
         "half length), got 0.009 m"},
        {"\"s\": 0.04", "\"s\": 0.07",
         "fingers[0].joints[0].contacts[1].s: expected a distance from 0 to 0.06 m along the box face (the link's "
         "length), got 0.07 m"},
        {"\"on\": \"face\"", "\"on\": \"edge\"",
         "fingers[0].joints[0].contacts[1].on: expected \"pinned\", \"face\" or \"segment\", got \"edge\""},
    };
    for (const BadProfile& c : cases) {
        std::string bad = text;
        ASSERT_NE(bad.find(c.from), std::string::npos) << c.from;
        bad.replace(bad.find(c.from), std::string(c.from).size(), c.to);
        const LoadResult r = parseProject(bad);
        ASSERT_FALSE(r.ok()) << c.to;
        EXPECT_EQ(r.error.message.substr(0, std::string(c.message).size()), c.message) << r.error.message;
    }
}

// ---------------------------------------------------------------------------------------------
// Migration of every shipped example

/// The grasp as version 6 described it: every contact pinned, no profile.
Grasp pinnedEverywhere(Grasp g)
{
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                setByHand(c, ContactValue::Geometry);
            }
            j.link.profile.clear();
            j.link.surface = {};
        }
    }
    return g;
}

TEST(ProfileMigration, EveryExampleOfVersion6MigratesAndAnalysesBitForBitAsBefore)
{
    // The examples that existed in version 6 (tests/data/v6 keeps each as it was then); those
    // added later (the tendon examples, version 8 keys) have no version 6 form.
    const std::vector<std::string> names = grasps("tests/data/v6");
    ASSERT_EQ(names.size(), 14u);
    for (const std::string& name : names) {
        SCOPED_TRACE(name);
        const LoadResult old = parseProject(readText(sourcePath("tests/data/v6/" + name)));
        ASSERT_TRUE(old.ok()) << old.error.message;
        EXPECT_TRUE(old.notes.empty());
        // Load old -> save -> equals the shipped (canonical, version 7) file.
        const std::string shipped = readText(sourcePath("projects/" + name));
        EXPECT_EQ(serializeProject(*old.grasp), shipped);
        // Every contact of a link lies on a segment at s = 0, and the contact is exactly as pinned.
        const Grasp pinned = pinnedEverywhere(*old.grasp);
        int onSegments = 0;
        for (const Finger& f : old.grasp->fingers) {
            for (const Joint& j : f.joints) {
                for (const Contact& c : j.link.contacts) {
                    onSegments += c.on == ContactPlace::Segment ? 1 : 0;
                    EXPECT_EQ(c.arc, 0.0);
                }
            }
        }
        EXPECT_GT(onSegments, 0);
        // The analysis, as the CLI writes it, is the version 6 grasp's bit for bit, not to a tolerance
        // (tests/data/golden holds it; CliAnalyze.EveryProjectMatchesItsGoldenAnalysis compares).
        const Analysis a = analyze(*old.grasp);
        const Analysis b = analyze(pinned);
        EXPECT_EQ(analysisToJson(a, *old.grasp), analysisToJson(b, pinned));
    }
}

TEST(ProfileMigration, EveryShippedExampleWritesTheValuesItsProfileGives)
{
    // The derived fields written for readers equal the derived ones: loading notes nothing.
    for (const std::string& name : exampleNames()) {
        SCOPED_TRACE(name);
        const LoadResult r = parseProject(readText(sourcePath("projects/" + name)));
        ASSERT_TRUE(r.ok()) << r.error.message;
        EXPECT_TRUE(r.notes.empty()) << r.notes.front();
        Grasp again = *r.grasp;
        EXPECT_FALSE(deriveContactGeometry(again));
    }
}

TEST(ProfileMigration, AVersion6FileWithAVersion7KeyIsRefused)
{
    std::string text = readText(sourcePath("tests/data/v6/paper-example.grasp.json"));
    const std::string at = "\"thickness\"";
    text.insert(text.find(at), "\"profile\": [], ");
    const LoadResult r = parseProject(text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.message,
              "fingers[0].joints[0].profile: format version 6 has no profile (it came with version 7)");
}

// ---------------------------------------------------------------------------------------------
// Closing makes and breaks contacts

/// One revolute finger, its link's right face turned towards a disc; a fingertip segment.
Grasp openFinger()
{
    Grasp g;
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.02;
    Finger f;
    f.base = {-0.03, -0.06, std::numbers::pi / 2.0};
    Joint j;
    j.stiffness = 1.0;
    j.initialValue = 0.3; // open: turned away from the object
    j.closingDirection = -1;
    j.link.length = 0.08;
    j.link.thickness = 0.01;
    j.link.surface.surfaceStiffness = Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal();
    f.joints.push_back(j);
    g.fingers.push_back(f);
    Finger other = f;
    other.base = {0.03, -0.06, std::numbers::pi / 2.0};
    other.joints[0].initialValue = -0.3;
    other.joints[0].closingDirection = 1;
    g.fingers.push_back(other);
    return g;
}

TEST(ProfileClosing, ALinkThatTouchesWithItsFaceGetsAContactOnIt)
{
    const Grasp g = openFinger();
    CloseHandOptions options;
    options.balance = false;
    const CloseHandResult r = closeHand(g, options);
    ASSERT_TRUE(r.grasp.has_value());
    EXPECT_EQ(r.createdContacts, 2) << (r.problems.empty() ? "" : r.problems.front());
    for (const Finger& f : r.grasp->fingers) {
        const Link& link = f.joints[0].link;
        ASSERT_EQ(link.contacts.size(), 1u);
        const Contact& c = link.contacts[0];
        EXPECT_EQ(c.on, ContactPlace::BoxFace);
        EXPECT_TRUE(c.kappaObjectFromOutline);
        EXPECT_EQ(c.surfaceStiffness, link.surface.surfaceStiffness);
        EXPECT_EQ(c, contactOnElement(link, c)); // its geometry is the face's
    }
    EXPECT_TRUE(r.problems.empty()) << r.problems.front();
    // The contact lies on the outline: within the closing tolerance of 1e-7 m.
    const ObjectOutline outline(*r.grasp);
    const FingerFrames frames = fingerFrames(r.grasp->fingers[0]);
    const Eigen::Vector2d p =
        (frames.joints[0] * contactFrameOnLink(r.grasp->fingers[0].joints[0].link.contacts[0])).topRightCorner<2, 1>();
    EXPECT_LE(std::abs(outline.closestPoint(p).signedDistance), 1e-7);
}

TEST(ProfileClosing, ASegmentThatTouchesGetsTheContactAndOneThatLeavesLosesIt)
{
    Grasp g = openFinger();
    // A fingertip boss on the right (the side facing the object), 4 mm proud of the face.
    for (Finger& f : g.fingers) {
        Link& link = f.joints[0].link;
        ProfileSegment tip;
        tip.side = f.joints[0].closingDirection < 0 ? Side::Right : Side::Left;
        tip.position = 0.06;
        tip.surfaceOffset = 0.009;
        tip.kappaFinger = 200.0;
        tip.halfLength = 0.005;
        SurfaceMaterial grip;
        grip.surfaceStiffness = Eigen::Vector3d(900.0, 900.0, 5.0).asDiagonal();
        grip.friction = 0.8;
        grip.model = ContactModel::Sticking;
        tip.material = grip;
        link.profile.push_back(tip);
        // A stale contact on the face, which the closed link will not touch.
        Contact stale = contactOn(link, -1, tip.side, 0.01);
        stale.normalForce = 1.0;
        stale.kappaObject = 50.0;
        link.contacts.push_back(stale);
    }
    CloseHandOptions options;
    options.balance = false;
    const CloseHandResult r = closeHand(g, options);
    ASSERT_TRUE(r.grasp.has_value());
    EXPECT_EQ(r.removedContacts, 2);
    EXPECT_EQ(r.createdContacts, 2);
    for (const Finger& f : r.grasp->fingers) {
        const Link& link = f.joints[0].link;
        ASSERT_EQ(link.contacts.size(), 1u);
        const Contact& c = link.contacts[0];
        EXPECT_EQ(c.on, ContactPlace::Segment);
        EXPECT_EQ(c.friction, 0.8); // the segment's material
        EXPECT_EQ(c.model, ContactModel::Sticking);
        EXPECT_LE(std::abs(c.arc), link.profile[0].halfLength);
    }
}

// ---------------------------------------------------------------------------------------------
// Layout: beyond the link's ends

std::vector<LayoutFinding> beyondEnds(const Grasp& g)
{
    std::vector<LayoutFinding> out;
    for (const LayoutFinding& f : checkLayout(g)) {
        if (f.kind == FindingKind::BeyondLinkEnds) {
            out.push_back(f);
        }
    }
    return out;
}

TEST(ProfileLayout, ASegmentPastTheEndOfItsLinkIsAnErrorAndOneReachingBackIsNot)
{
    Grasp g = profiledGrasp();
    EXPECT_TRUE(beyondEnds(g).empty());
    Link& link = g.fingers[0].joints[0].link;
    // Reaching back: its arc (6 mm each side) comes back over the end, 4 mm past it.
    link.profile[0].position = link.length + 0.004;
    deriveContactGeometry(g);
    EXPECT_TRUE(beyondEnds(g).empty());
    // Wholly past the end: an error that names the segment and the distance.
    link.profile[0].position = link.length + 0.02;
    link.contacts[0].arc = 0.0;
    deriveContactGeometry(g);
    const std::vector<LayoutFinding> past = beyondEnds(g);
    ASSERT_EQ(past.size(), 1u);
    EXPECT_EQ(past[0].severity, FindingSeverity::Error);
    const std::string start = "fingers[0].joints[0].profile[0]: the profile segment lies ";
    EXPECT_EQ(past[0].message.substr(0, start.size()), start);
    EXPECT_GT(past[0].value, 0.0);
    EXPECT_LT(past[0].value, 0.02);
    EXPECT_NE(past[0].message.find("past the end of its link"), std::string::npos) << past[0].message;
    // A pinned contact whose pad lies behind the joint.
    Grasp h = profiledGrasp();
    Contact behind = h.fingers[0].joints[0].link.contacts[1];
    setByHand(behind, ContactValue::Geometry);
    behind.position = -0.02;
    h.fingers[0].joints[0].link.contacts.push_back(behind);
    const std::vector<LayoutFinding> back = beyondEnds(h);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_NE(back[0].message.find("fingers[0].joints[0].contacts[2]: the contact's pad lies 15.000 mm behind its "
                                   "joint"),
              std::string::npos)
        << back[0].message;
}

TEST(ProfileLayout, ALinkOfLengthZeroThatCarriesAContactIsAnError)
{
    Grasp g = profiledGrasp();
    Joint zero;
    zero.stiffness = 1.0;
    zero.link.length = 0.0;
    zero.link.thickness = 0.01;
    Contact c;
    c.position = 0.0075;
    c.surfaceOffset = 0.005;
    c.normalForce = 1.0;
    c.kappaObject = 50.0;
    zero.link.contacts.push_back(c);
    g.fingers[0].joints.push_back(zero);
    const std::vector<LayoutFinding> found = beyondEnds(g);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].message, "fingers[0].joints[1]: a link of length 0 carries 1 contact and 0 profile segments: "
                                "there is no link for them to lie on (give it a length, or move them to a link that "
                                "has one)");
    // Without the contact it is clean.
    g.fingers[0].joints[1].link.contacts.clear();
    EXPECT_TRUE(beyondEnds(g).empty());
}

TEST(ProfileLayout, NoShippedExampleHasAnythingBeyondItsLinks)
{
    for (const std::string& name : exampleNames()) {
        const LoadResult r = parseProject(readText(sourcePath("projects/" + name)));
        ASSERT_TRUE(r.ok()) << name;
        EXPECT_TRUE(beyondEnds(*r.grasp).empty()) << name << ": " << beyondEnds(*r.grasp).front().message;
    }
}

} // namespace
} // namespace prehensile
