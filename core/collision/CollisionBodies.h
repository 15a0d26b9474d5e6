#pragma once
// Box2D shapes of the layout. Internal to core/collision: no Box2D type leaves this folder.

#include "collision/LayoutFinding.h"
#include "geometry/ObjectOutline.h"
#include "model/Grasp.h"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_polygon_shape.h>

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace prehensile::collision {

/// Box2D works in float and is tuned for bodies of 0.1 to 10 units (its slop is 0.005 units):
/// the layout goes to Box2D in millimetres, relative to an origin near the object.
struct BoxUnits {
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    static constexpr double perMetre = 1000.0;

    b2Vec2 toBox(const Eigen::Vector2d& p) const
    {
        const Eigen::Vector2d q = (p - origin) * perMetre;
        return {static_cast<float>(q.x()), static_cast<float>(q.y())};
    }
    Eigen::Vector2d fromBox(const b2Vec2& p) const { return origin + Eigen::Vector2d(p.x, p.y) / perMetre; }
};

/// A link box or a palm disc.
struct Body {
    LayoutPart part;
    bool disc = false;
    b2PolygonShape polygon;
    b2CircleShape circle;
    b2AABB bounds;
};

/// The object: an exact disc for a circle outline, convex polygons (at most b2_maxPolygonVertices
/// each) of the tessellated outline otherwise.
struct ObjectBody {
    bool disc = false;
    b2CircleShape circle;
    std::vector<b2PolygonShape> pieces;
    std::vector<b2AABB> pieceBounds;
    b2AABB bounds;
};

/// How deep two shapes overlap (m) and where (the deepest manifold point, base frame).
struct Overlap {
    double depth = 0.0;
    Eigen::Vector2d place = Eigen::Vector2d::Zero();
};

/// Chords along a pad's surface in its polygons (with the two roots, Box2D's 8 vertices at most).
inline constexpr int padPolygonSegments = 5;

/// Links as boxes (length x thickness about the axis; none for a zero length or thickness) with
/// the pads of their contacts (PadSurface, each piece a body of the link), and the palm: the
/// grasp's plate when it has one (palmBodies), else a palm disc at each finger base whose first
/// link has a thickness (radius half of it).
std::vector<Body> layoutBodies(const Grasp& grasp, const BoxUnits& units);

/// The palm plate as bodies of part Palm (finger -1): a box along each segment of its mid-line and
/// a disc at each point, the thickness across: together every point within half the thickness of
/// the mid-line.
std::vector<Body> palmBodies(const Palm& palm, const BoxUnits& units);

/// The palm plate's boxes, one along each segment of its mid-line as thick as the plate,
/// counter-clockwise corners in the base frame (a segment of no length has none).
std::vector<std::array<Eigen::Vector2d, 4>> palmSegmentBoxes(const Palm& palm);

/// The first link's mount: the part of link 0 within this distance of its joint along the link
/// sits in the palm by design (the palm's thickness and the link's together), m.
double mountLength(const Palm& palm, const Link& firstLink);

/// Link 0 of a finger past its mount (the box from mountLength to its end), or nothing when the
/// link ends within it: the part that must stay out of the palm.
std::optional<Body> firstLinkPastMount(const Grasp& grasp, int finger, const BoxUnits& units);

/// Most vertices of the object's polygon; a finer tessellation is coarsened to fit.
inline constexpr std::size_t maxObjectVertices = 512;
ObjectBody objectBody(const ObjectOutline& outline, double chordTolerance, const BoxUnits& units);

/// Deepest overlap of two bodies, or nothing when they are apart.
std::optional<Overlap> overlap(const Body& a, const Body& b, const BoxUnits& units);
/// Deepest overlap of a body with any piece of the object, or nothing.
std::optional<Overlap> overlap(const Body& a, const ObjectBody& object, const BoxUnits& units);

} // namespace prehensile::collision
