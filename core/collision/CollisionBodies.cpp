#include "collision/CollisionBodies.h"

#include "geometry/ConvexDecomposition.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "model/Tolerances.h"

#include <algorithm>
#include <cmath>

namespace prehensile::collision {

namespace {

b2Transform identity()
{
    b2Transform xf;
    xf.SetIdentity();
    return xf;
}

/// Fills a polygon from counter-clockwise convex vertices (Box2D units) without b2PolygonShape::Set,
/// whose hull step welds vertices closer than 0.0025 units; the skin radius is 0 (exact shapes).
bool setPolygon(b2PolygonShape& shape, const std::vector<b2Vec2>& vertices)
{
    std::vector<b2Vec2> v;
    for (const b2Vec2& p : vertices) {
        if (v.empty() || (p - v.back()).LengthSquared() > tolerances::box2dSamePointSquared) {
            v.push_back(p);
        }
    }
    while (v.size() > 1 && (v.front() - v.back()).LengthSquared() <= tolerances::box2dSamePointSquared) {
        v.pop_back();
    }
    if (v.size() < 3 || v.size() > static_cast<std::size_t>(b2_maxPolygonVertices)) {
        return false;
    }
    const int n = static_cast<int>(v.size());
    shape.m_count = n;
    shape.m_radius = 0.0f;
    b2Vec2 centroid(0.0f, 0.0f);
    for (int k = 0; k < n; ++k) {
        shape.m_vertices[k] = v[static_cast<std::size_t>(k)];
        const b2Vec2 edge = v[static_cast<std::size_t>((k + 1) % n)] - v[static_cast<std::size_t>(k)];
        b2Vec2 normal(edge.y, -edge.x);
        normal.Normalize();
        shape.m_normals[k] = normal;
        centroid += v[static_cast<std::size_t>(k)];
    }
    shape.m_centroid = (1.0f / static_cast<float>(n)) * centroid;
    return true;
}

b2AABB polygonBounds(const b2PolygonShape& shape)
{
    b2AABB box;
    shape.ComputeAABB(&box, identity(), 0);
    return box;
}

b2AABB circleBounds(const b2CircleShape& shape)
{
    b2AABB box;
    shape.ComputeAABB(&box, identity(), 0);
    return box;
}

bool boundsOverlap(const b2AABB& a, const b2AABB& b)
{
    return b2TestOverlap(a, b);
}

std::optional<Overlap> deepest(const b2Manifold& manifold, float radiusA, float radiusB, const BoxUnits& units)
{
    if (manifold.pointCount == 0) {
        return std::nullopt;
    }
    b2WorldManifold world;
    world.Initialize(&manifold, identity(), radiusA, identity(), radiusB);
    Overlap best;
    bool any = false;
    for (int i = 0; i < manifold.pointCount; ++i) {
        const double depth = -static_cast<double>(world.separations[i]) / BoxUnits::perMetre;
        if (!any || depth > best.depth) {
            best.depth = depth;
            best.place = units.fromBox(world.points[i]);
            any = true;
        }
    }
    if (best.depth < 0.0) {
        return std::nullopt;
    }
    return best;
}

std::optional<Overlap> collide(const b2PolygonShape& a, const b2PolygonShape& b, const BoxUnits& units)
{
    b2Manifold m;
    b2CollidePolygons(&m, &a, identity(), &b, identity());
    return deepest(m, a.m_radius, b.m_radius, units);
}

std::optional<Overlap> collide(const b2PolygonShape& a, const b2CircleShape& b, const BoxUnits& units)
{
    b2Manifold m;
    b2CollidePolygonAndCircle(&m, &a, identity(), &b, identity());
    return deepest(m, a.m_radius, b.m_radius, units);
}

std::optional<Overlap> collide(const b2CircleShape& a, const b2CircleShape& b, const BoxUnits& units)
{
    b2Manifold m;
    b2CollideCircles(&m, &a, identity(), &b, identity());
    return deepest(m, a.m_radius, b.m_radius, units);
}

void keepDeeper(std::optional<Overlap>& best, const std::optional<Overlap>& o)
{
    if (o && (!best || o->depth > best->depth)) {
        best = o;
    }
}

} // namespace

std::vector<Body> layoutBodies(const Grasp& grasp, const BoxUnits& units)
{
    std::vector<Body> bodies;
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& finger = grasp.fingers[i];
        const FingerFrames frames = fingerFrames(finger);
        const int fi = static_cast<int>(i);
        if (!grasp.palm && !finger.joints.empty() && finger.joints.front().link.thickness > 0.0) {
            Body palm;
            palm.part = {LayoutPart::Kind::Palm, fi, -1, -1};
            palm.disc = true;
            palm.circle.m_p = units.toBox(frames.base.topRightCorner<2, 1>());
            palm.circle.m_radius = static_cast<float>(0.5 * finger.joints.front().link.thickness * BoxUnits::perMetre);
            palm.bounds = circleBounds(palm.circle);
            bodies.push_back(palm);
        }
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const Link& link = finger.joints[j].link;
            if (!(link.length > 0.0) || !(link.thickness > 0.0)) {
                continue;
            }
            const Transform2& f = frames.joints[j];
            const double h = 0.5 * link.thickness;
            const Eigen::Vector2d corners[4] = {{0.0, -h}, {link.length, -h}, {link.length, h}, {0.0, h}};
            std::vector<b2Vec2> v;
            for (const Eigen::Vector2d& c : corners) {
                v.push_back(units.toBox(f.topLeftCorner<2, 2>() * c + f.topRightCorner<2, 1>()));
            }
            Body body;
            body.part = {LayoutPart::Kind::Link, fi, static_cast<int>(j), -1};
            if (setPolygon(body.polygon, v)) {
                body.bounds = polygonBounds(body.polygon);
                bodies.push_back(body);
            }
            // The pads (its profile segments and the pads of its pinned contacts): part of the link,
            // so the same body for every check.
            for (const LinkPad& linkPad : linkPads(link)) {
                for (const auto& piece : linkPad.surface.bodyPieces(padPolygonSegments)) {
                    std::vector<b2Vec2> pv;
                    for (const Eigen::Vector2d& p : piece) {
                        pv.push_back(units.toBox(f.topLeftCorner<2, 2>() * p + f.topRightCorner<2, 1>()));
                    }
                    Body pad;
                    pad.part = body.part;
                    if (setPolygon(pad.polygon, pv)) {
                        pad.bounds = polygonBounds(pad.polygon);
                        bodies.push_back(pad);
                    }
                }
            }
        }
    }
    if (grasp.palm) {
        for (Body& b : palmBodies(*grasp.palm, units)) {
            bodies.push_back(b);
        }
    }
    return bodies;
}

std::vector<Body> palmBodies(const Palm& palm, const BoxUnits& units)
{
    std::vector<Body> bodies;
    const double h = 0.5 * palm.thickness;
    const LayoutPart part{LayoutPart::Kind::Palm, -1, -1, -1};
    for (const Eigen::Vector2d& p : palm.points) {
        Body disc;
        disc.part = part;
        disc.disc = true;
        disc.circle.m_p = units.toBox(p);
        disc.circle.m_radius = static_cast<float>(h * BoxUnits::perMetre);
        disc.bounds = circleBounds(disc.circle);
        bodies.push_back(disc);
    }
    for (const std::array<Eigen::Vector2d, 4>& q : palmSegmentBoxes(palm)) {
        Body box;
        box.part = part;
        if (setPolygon(box.polygon, {units.toBox(q[0]), units.toBox(q[1]), units.toBox(q[2]), units.toBox(q[3])})) {
            box.bounds = polygonBounds(box.polygon);
            bodies.push_back(box);
        }
    }
    return bodies;
}

std::vector<std::array<Eigen::Vector2d, 4>> palmSegmentBoxes(const Palm& palm)
{
    std::vector<std::array<Eigen::Vector2d, 4>> boxes;
    const std::size_t n = palm.points.size();
    const double h = 0.5 * palm.thickness;
    const std::size_t segments = palm.closed && n > 2 ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t k = 0; k < segments; ++k) {
        const Eigen::Vector2d a = palm.points[k];
        const Eigen::Vector2d b = palm.points[(k + 1) % n];
        const Eigen::Vector2d along = b - a;
        if (!(along.norm() > 0.0)) {
            continue;
        }
        const Eigen::Vector2d across = Eigen::Vector2d(-along.y(), along.x()).normalized() * h;
        boxes.push_back({a - across, b - across, b + across, a + across});
    }
    return boxes;
}

double mountLength(const Palm& palm, const Link& firstLink)
{
    return palm.thickness + firstLink.thickness;
}

std::optional<Body> firstLinkPastMount(const Grasp& grasp, int finger, const BoxUnits& units)
{
    const Finger& f = grasp.fingers[static_cast<std::size_t>(finger)];
    if (!grasp.palm || f.joints.empty()) {
        return std::nullopt;
    }
    const Link& link = f.joints.front().link;
    const double from = mountLength(*grasp.palm, link);
    if (!(link.length > from) || !(link.thickness > 0.0)) {
        return std::nullopt;
    }
    const Transform2 frame = fingerFrames(f).joints.front();
    const double h = 0.5 * link.thickness;
    const Eigen::Vector2d corners[4] = {{from, -h}, {link.length, -h}, {link.length, h}, {from, h}};
    std::vector<b2Vec2> v;
    for (const Eigen::Vector2d& c : corners) {
        v.push_back(units.toBox(frame.topLeftCorner<2, 2>() * c + frame.topRightCorner<2, 1>()));
    }
    Body body;
    body.part = {LayoutPart::Kind::Link, finger, 0, -1};
    if (!setPolygon(body.polygon, v)) {
        return std::nullopt;
    }
    body.bounds = polygonBounds(body.polygon);
    return body;
}

ObjectBody objectBody(const ObjectOutline& outline, double chordTolerance, const BoxUnits& units)
{
    ObjectBody object;
    if (outline.empty()) {
        return object;
    }
    if (outline.kind() == OutlineKind::Circle) {
        object.disc = true;
        object.circle.m_p = units.toBox(outline.frame().topRightCorner<2, 1>());
        object.circle.m_radius = static_cast<float>(outline.boundingRadius() * BoxUnits::perMetre);
        object.bounds = circleBounds(object.circle);
        return object;
    }
    // Ear clipping is quadratic in the vertices: a polygon of many reflex corners with large
    // fillets would tessellate into some 10^5 points. Past maxObjectVertices the chords are
    // coarsened (four times the tolerance halves the chords of an arc) until it fits.
    Polygon2 polygon = outline.tessellate(chordTolerance);
    for (double tolerance = chordTolerance; polygon.size() > maxObjectVertices;) {
        tolerance *= 4.0;
        polygon = outline.tessellate(tolerance);
    }
    const std::vector<Polygon2> pieces = convexPieces(polygon, b2_maxPolygonVertices);
    bool first = true;
    for (const Polygon2& piece : pieces) {
        std::vector<b2Vec2> v;
        for (const Eigen::Vector2d& p : piece) {
            v.push_back(units.toBox(p));
        }
        b2PolygonShape shape;
        if (!setPolygon(shape, v)) {
            continue;
        }
        object.pieces.push_back(shape);
        object.pieceBounds.push_back(polygonBounds(shape));
        if (first) {
            object.bounds = object.pieceBounds.back();
            first = false;
        } else {
            object.bounds.Combine(object.pieceBounds.back());
        }
    }
    return object;
}

std::optional<Overlap> overlap(const Body& a, const Body& b, const BoxUnits& units)
{
    if (!boundsOverlap(a.bounds, b.bounds)) {
        return std::nullopt;
    }
    if (a.disc && b.disc) {
        return collide(a.circle, b.circle, units);
    }
    if (a.disc) {
        return collide(b.polygon, a.circle, units);
    }
    if (b.disc) {
        return collide(a.polygon, b.circle, units);
    }
    return collide(a.polygon, b.polygon, units);
}

std::optional<Overlap> overlap(const Body& a, const ObjectBody& object, const BoxUnits& units)
{
    if (!boundsOverlap(a.bounds, object.bounds)) {
        return std::nullopt;
    }
    if (object.disc) {
        return a.disc ? collide(a.circle, object.circle, units) : collide(a.polygon, object.circle, units);
    }
    std::optional<Overlap> best;
    for (std::size_t k = 0; k < object.pieces.size(); ++k) {
        if (!boundsOverlap(a.bounds, object.pieceBounds[k])) {
            continue;
        }
        keepDeeper(best,
                   a.disc ? collide(object.pieces[k], a.circle, units) : collide(a.polygon, object.pieces[k], units));
    }
    return best;
}

} // namespace prehensile::collision
