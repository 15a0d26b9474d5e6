#include "geometry/OutlineHandles.h"
#include "geometry/ObjectOutline.h"

#include <gtest/gtest.h>
#include <numbers>

using namespace prehensile;

namespace {

ObjectShape makeShape(OutlineKind kind)
{
    ObjectShape s;
    s.kind = kind;
    s.placement = {0.004, -0.003, 0.4};
    switch (kind) {
    case OutlineKind::Circle:
        s.radius = 0.025;
        break;
    case OutlineKind::Ellipse:
        s.semiAxisX = 0.04;
        s.semiAxisY = 0.015;
        break;
    case OutlineKind::Stadium:
        s.length = 0.06;
        s.radius = 0.012;
        break;
    case OutlineKind::RoundedPolygon:
        s.vertices = {{-0.02, -0.01}, {0.03, -0.012}, {0.025, 0.02}, {-0.015, 0.018}};
        s.radius = 0.003;
        break;
    case OutlineKind::Path: {
        PathSegment a;
        a.from = {-0.02, -0.01};
        a.to = {0.02, -0.01};
        PathSegment b;
        b.kind = PathSegmentKind::Arc;
        b.from = a.to;
        b.to = {0.02, 0.01};
        b.sweep = std::numbers::pi;
        PathSegment c;
        c.kind = PathSegmentKind::Bezier;
        c.from = b.to;
        c.control1 = {0.0, 0.02};
        c.control2 = {-0.01, 0.02};
        c.to = a.from;
        s.path = {a, b, c};
        break;
    }
    case OutlineKind::None:
        break;
    }
    return s;
}

const Pose2 objectPose{0.01, 0.02, -0.7};

/// The point of the outline frame that a base-frame point is.
Eigen::Vector2d toOutline(const ObjectShape& s, const Eigen::Vector2d& p)
{
    const Transform2 t = rigidInverse(fromPose(objectPose) * fromPose(s.placement));
    return t.topLeftCorner<2, 2>() * p + t.topRightCorner<2, 1>();
}

Eigen::Vector2d fromOutline(const ObjectShape& s, const Eigen::Vector2d& local)
{
    const Transform2 t = fromPose(objectPose) * fromPose(s.placement);
    return t.topLeftCorner<2, 2>() * local + t.topRightCorner<2, 1>();
}

} // namespace

TEST(OutlineHandles, SizeHandlesLieOnTheOutlineAndVerticesAtTheCorners)
{
    for (OutlineKind kind : {OutlineKind::Circle, OutlineKind::Ellipse, OutlineKind::Stadium}) {
        const ObjectShape s = makeShape(kind);
        const ObjectOutline outline(s, objectPose);
        const std::vector<OutlineHandle> handles = outlineHandles(s, objectPose);
        ASSERT_EQ(handles.size(), kind == OutlineKind::Circle ? 1u : 2u);
        for (const OutlineHandle& h : handles) {
            EXPECT_NEAR(outline.signedDistance(h.point), 0.0, 1e-12) << static_cast<int>(kind);
        }
    }
    const ObjectShape poly = makeShape(OutlineKind::RoundedPolygon);
    const std::vector<OutlineHandle> handles = outlineHandles(poly, objectPose);
    ASSERT_EQ(handles.size(), 4u);
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(handles[k].role, OutlineHandleRole::Vertex);
        EXPECT_EQ(handles[k].vertex, k);
        EXPECT_LT((toOutline(poly, handles[k].point) - poly.vertices[k]).norm(), 1e-15);
    }
    EXPECT_TRUE(outlineHandles(ObjectShape{}, objectPose).empty());
}

TEST(OutlineHandles, DraggingASizeHandleSetsTheSizeAlongItsAxis)
{
    const ObjectShape c = makeShape(OutlineKind::Circle);
    auto moved = moveOutlineHandle(c, objectPose, 0, fromOutline(c, {0.03, 0.04}));
    ASSERT_TRUE(moved);
    EXPECT_NEAR(moved->radius, 0.05, 1e-15);
    EXPECT_EQ(moved->placement, c.placement);

    const ObjectShape e = makeShape(OutlineKind::Ellipse);
    moved = moveOutlineHandle(e, objectPose, 0, fromOutline(e, {-0.055, 0.01}));
    ASSERT_TRUE(moved);
    EXPECT_NEAR(moved->semiAxisX, 0.055, 1e-15);
    EXPECT_EQ(moved->semiAxisY, e.semiAxisY);
    moved = moveOutlineHandle(e, objectPose, 1, fromOutline(e, {0.3, 0.021}));
    ASSERT_TRUE(moved);
    EXPECT_NEAR(moved->semiAxisY, 0.021, 1e-15);
    EXPECT_EQ(moved->semiAxisX, e.semiAxisX);

    const ObjectShape st = makeShape(OutlineKind::Stadium);
    moved = moveOutlineHandle(st, objectPose, 0, fromOutline(st, {0.062, 0.005}));
    ASSERT_TRUE(moved);
    EXPECT_NEAR(moved->length, 2.0 * (0.062 - 0.012), 1e-15);
    EXPECT_EQ(moved->radius, st.radius);
    moved = moveOutlineHandle(st, objectPose, 1, fromOutline(st, {0.01, -0.02}));
    ASSERT_TRUE(moved);
    EXPECT_NEAR(moved->radius, 0.02, 1e-15);
    EXPECT_EQ(moved->length, st.length);
}

TEST(OutlineHandles, SizesStopAtTheMinimumInsteadOfVanishing)
{
    const ObjectShape c = makeShape(OutlineKind::Circle);
    auto moved = moveOutlineHandle(c, objectPose, 0, fromOutline(c, {0.0, 0.0}));
    ASSERT_TRUE(moved);
    EXPECT_EQ(moved->radius, minimumOutlineSize);
    const ObjectShape st = makeShape(OutlineKind::Stadium);
    moved = moveOutlineHandle(st, objectPose, 0, fromOutline(st, {0.005, 0.0})); // inside the end circle
    ASSERT_TRUE(moved);
    EXPECT_EQ(moved->length, minimumOutlineSize);
}

TEST(OutlineHandles, AVertexMoveThatCrossesThePolygonIsRefused)
{
    const ObjectShape p = makeShape(OutlineKind::RoundedPolygon);
    auto moved = moveOutlineHandle(p, objectPose, 2, fromOutline(p, {0.035, 0.03}));
    ASSERT_TRUE(moved);
    EXPECT_LT((moved->vertices[2] - Eigen::Vector2d(0.035, 0.03)).norm(), 1e-15);
    EXPECT_EQ(moved->vertices[0], p.vertices[0]);
    // Vertex 2 dragged below edge 0-1: edge 2-3 crosses it.
    EXPECT_FALSE(moveOutlineHandle(p, objectPose, 2, fromOutline(p, {0.0, -0.03})));
    // Onto its neighbour: a zero-length edge.
    EXPECT_FALSE(moveOutlineHandle(p, objectPose, 2, fromOutline(p, p.vertices[1])));
    EXPECT_FALSE(moveOutlineHandle(p, objectPose, 4, fromOutline(p, {0.0, 0.0})));
    EXPECT_FALSE(moveOutlineHandle(p, objectPose, -1, fromOutline(p, {0.0, 0.0})));
}

TEST(OutlineHandles, SimplePolygons)
{
    EXPECT_TRUE(isSimplePolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    EXPECT_TRUE(isSimplePolygon({{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}})); // reflex corner
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));          // bow tie
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));          // repeated vertex
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {2, 0}, {1, 0}}));                  // folds back on itself
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {1, 0}}));
}

TEST(OutlineHandles, ChangingTheKindKeepsTheExtents)
{
    const ObjectShape e = makeShape(OutlineKind::Ellipse); // 40 x 15 mm half-extents
    const ObjectShape c = outlineOfKind(e, OutlineKind::Circle, {});
    EXPECT_EQ(c.kind, OutlineKind::Circle);
    EXPECT_EQ(c.radius, 0.04);
    EXPECT_EQ(c.placement, e.placement);
    const ObjectShape st = outlineOfKind(e, OutlineKind::Stadium, {});
    EXPECT_EQ(st.radius, 0.015);
    EXPECT_NEAR(0.5 * st.length + st.radius, 0.04, 1e-15);
    EXPECT_EQ(st.placement, e.placement);
    const ObjectShape p = outlineOfKind(e, OutlineKind::RoundedPolygon, {});
    ASSERT_EQ(p.vertices.size(), 4u);
    EXPECT_EQ(p.vertices[2], Eigen::Vector2d(0.04, 0.015));
    EXPECT_NEAR(p.radius, 0.003, 1e-15);
    EXPECT_TRUE(isSimplePolygon(p.vertices));

    // A tall ellipse becomes a stadium turned a quarter turn, with the same extents.
    ObjectShape tall = e;
    std::swap(tall.semiAxisX, tall.semiAxisY);
    const ObjectShape ts = outlineOfKind(tall, OutlineKind::Stadium, {});
    EXPECT_NEAR(ts.placement.theta, tall.placement.theta + 0.5 * std::numbers::pi, 1e-15);
    EXPECT_EQ(ts.radius, 0.015);
    EXPECT_NEAR(0.5 * ts.length + ts.radius, 0.04, 1e-15);

    // From no outline: the half-extents of the contact points, then scaled to touch them in the
    // least-squares sense: two points on the ellipse 30 x 20 mm keep it (golden section to
    // rounding, 1e-12 m), and its axes keep their ratio.
    const double t = 0.3;
    const Eigen::Vector2d onIt(0.03 * std::cos(t), 0.02 * std::sin(t));
    const ObjectShape fromPoints = outlineOfKind({}, OutlineKind::Ellipse, {{0.03, 0.0}, {0.0, -0.02}, onIt});
    EXPECT_NEAR(fromPoints.semiAxisX, 0.03, 1e-12);
    EXPECT_NEAR(fromPoints.semiAxisY, 0.02, 1e-12);
    EXPECT_EQ(fromPoints.placement, Pose2{});
    // Contacts 25 mm from the origin in every direction: the circle through them.
    const ObjectShape circle =
        outlineOfKind({}, OutlineKind::Circle, {{0.025, 0.0}, {0.0, 0.025}, {-0.0125, -0.0216506350946}});
    EXPECT_NEAR(circle.radius, 0.025, 1e-12);
    // Points 24 and 26 mm away: the least-squares radius is their mean. A minimum that is not
    // zero is found to about sqrt(machine epsilon) of the scale (golden section on a quadratic):
    // 1e-9 m.
    EXPECT_NEAR(outlineOfKind({}, OutlineKind::Circle, {{0.024, 0.0}, {0.0, 0.026}}).radius, 0.025, 1e-9);
    EXPECT_EQ(outlineOfKind({}, OutlineKind::Circle, {}).radius, 0.02);
    EXPECT_EQ(outlineOfKind(e, OutlineKind::None, {}).kind, OutlineKind::None);
}
