#include "geometry/OutlineContacts.h"
#include "LayoutTestGrasps.h"
#include "collision/LayoutFinding.h"
#include "collision/LayoutFindingFormat.h"
#include "geometry/ContactGeometry.h"
#include "geometry/PlacedContacts.h"

#include <gtest/gtest.h>
#include <numbers>

using namespace prehensile;

namespace {

Contact& contact(Grasp& g, int finger, int joint)
{
    return g.fingers[static_cast<std::size_t>(finger)].joints[static_cast<std::size_t>(joint)].link.contacts[0];
}

/// The contact's point and normal against the outline: (gap, angle between n_f and -n_o).
std::pair<double, double> fit(const Grasp& g, const ContactRef& ref)
{
    const ObjectOutline outline(g);
    for (const PlacedContact& pc : placedContacts(g)) {
        if (pc.ref.finger == ref.finger && pc.ref.joint == ref.joint && pc.ref.contact == ref.contact) {
            const OutlinePoint q = outline.closestPoint(pc.point());
            const Eigen::Vector2d n = pc.normal();
            const Eigen::Vector2d m = -q.normal;
            return {q.signedDistance, std::atan2(n.x() * m.y() - n.y() * m.x(), n.dot(m))};
        }
    }
    return {1e9, 1e9};
}

} // namespace

TEST(OutlineCurvatureAtContacts, PaperExampleIsOnItsStadiumEnds)
{
    const std::vector<ContactOutlinePoint> c = outlineCurvatureAtContacts(test::paperExampleWithOutline());
    ASSERT_EQ(c.size(), 4u);
    for (const ContactOutlinePoint& p : c) {
        EXPECT_NEAR(p.nearest.curvature, 100.0, 1e-12);
        EXPECT_NEAR(p.nearest.signedDistance, 0.0, 1e-15);
    }
    Grasp bare = test::paperExample();
    bare.objectShape = {}; // no outline: nothing to take a curvature from
    EXPECT_TRUE(outlineCurvatureAtContacts(bare).empty());
}

TEST(OutlineCurvatureAtContacts, AppliesOnlyToContactsThatFollowTheOutline)
{
    Grasp g = test::paperExampleWithOutline();
    contact(g, 0, 0).kappaObject = 20.0;
    contact(g, 0, 1).kappaObject = 20.0;
    contact(g, 0, 0).kappaObjectFromOutline = true;
    EXPECT_TRUE(deriveContactGeometry(g));
    EXPECT_NEAR(contact(g, 0, 0).kappaObject, 100.0, 1e-12);
    EXPECT_EQ(contact(g, 0, 1).kappaObject, 20.0);
    EXPECT_FALSE(deriveContactGeometry(g)); // nothing left to change
}

TEST(SnapContact, SlidesBackToTheTangentPoint)
{
    Grasp g = test::paperExampleWithOutline();
    const Contact original = contact(g, 0, 1);
    contact(g, 0, 1).position = 0.012;
    const SnapResult s = snapContactToOutline(g, {0, 1, 0});
    ASSERT_TRUE(s.contact) << s.message;
    EXPECT_NEAR(s.contact->position, original.position, 1e-10);
    EXPECT_NEAR(s.contact->normalTilt, 0.0, 1e-8);
    EXPECT_NEAR(s.contact->surfaceOffset, original.surfaceOffset, 1e-12);
    EXPECT_NEAR(s.touch.curvature, 100.0, 1e-12);
    EXPECT_LE(s.residual, 1e-12);
}

TEST(SnapContact, TiltsRoundTheCurvedSurfaceWhenTheObjectMoved)
{
    Grasp g = test::paperExampleWithOutline();
    g.objectPose.x += 0.002; // the object shifts right: the right finger's links now cut into it
    for (int finger = 0; finger < 1; ++finger) {
        for (int joint = 0; joint < 2; ++joint) {
            const SnapResult s = snapContactToOutline(g, {finger, joint, 0});
            ASSERT_TRUE(s.contact) << s.message;
            contact(g, finger, joint) = *s.contact;
            const auto [gap, angle] = fit(g, {finger, joint, 0});
            EXPECT_NEAR(gap, 0.0, 1e-9);
            EXPECT_NEAR(angle, 0.0, 1e-7);
            // The surface stays the 5 mm circle about its centre on the link axis.
            const Contact& c = contact(g, finger, joint);
            EXPECT_NEAR(c.surfaceOffset, 0.005 * std::cos(c.normalTilt), 1e-12);
        }
    }
    // Their surfaces now touch the outline: no gap or normal finding on the right finger.
    for (const LayoutFinding& f : checkLayout(g)) {
        if (f.parts[0].kind == LayoutPart::Kind::Contact && f.parts[0].finger == 0) {
            EXPECT_NE(f.kind, FindingKind::ContactGap) << f.message;
            EXPECT_NE(f.kind, FindingKind::NormalMismatch) << f.message;
        }
    }
    // The left finger's links are now 2 mm cos 45 deg from the object: they cannot reach it.
    const SnapResult left = snapContactToOutline(g, {1, 0, 0});
    EXPECT_FALSE(left.contact);
    EXPECT_NEAR(left.residual, 0.002 / std::numbers::sqrt2, 1e-9);
}

TEST(SnapContact, FlatSurfaceTangentAndCutting)
{
    Grasp g;
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = 0.02;
    Finger f;
    f.base = {-0.02, -0.025, 0.0}; // link upper face (offset 5 mm) tangent to the disc at (0, -20 mm)
    Joint j = test::layoutJoint(0.0, 0.04, 0.01);
    j.link.contacts.push_back(test::layoutContact(0.031, Side::Left, 0.005, 0.0, 50.0, 1.0));
    f.joints.push_back(j);
    g.fingers.push_back(f);
    SnapResult s = snapContactToOutline(g, {0, 0, 0});
    ASSERT_TRUE(s.contact) << s.message;
    EXPECT_NEAR(s.contact->position, 0.020, 1e-9);
    EXPECT_NEAR(s.contact->normalTilt, 0.0, 1e-7);
    // Raised by 1 mm the face cuts the disc: the nearest crossing, with the normal tilted to match.
    g.fingers[0].base.y += 0.001;
    s = snapContactToOutline(g, {0, 0, 0});
    ASSERT_TRUE(s.contact) << s.message;
    const double x = std::sqrt(0.02 * 0.02 - 0.019 * 0.019);
    EXPECT_NEAR(s.contact->position, 0.020 + x, 1e-12);
    EXPECT_NEAR(s.contact->normalTilt, std::asin(x / 0.02), 1e-12); // n_f = -(x, -19 mm) / r
    // Lowered by 3 mm it cannot reach.
    g.fingers[0].base.y -= 0.004;
    s = snapContactToOutline(g, {0, 0, 0});
    EXPECT_FALSE(s.contact);
    EXPECT_NE(s.message.find("fingers[0].joints[0].contacts[0]"), std::string::npos) << s.message;
    EXPECT_NE(s.message.find("3 mm away"), std::string::npos) << s.message;
}

TEST(SnapContact, NoOutlineOrNoContactIsAMessage)
{
    Grasp bare = test::paperExample();
    bare.objectShape = {};
    EXPECT_NE(snapContactToOutline(bare, {0, 0, 0}).message.find("no outline"), std::string::npos);
    EXPECT_NE(snapContactToOutline(test::paperExampleWithOutline(), {0, 5, 0}).message.find("no such contact"),
              std::string::npos);
}
