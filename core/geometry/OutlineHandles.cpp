#include "geometry/OutlineHandles.h"

#include "geometry/ObjectOutline.h"
#include "geometry/PlacedContacts.h"
#include "geometry/Transform2.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile {

namespace {

Transform2 outlineFrame(const ObjectShape& shape, const Pose2& objectPose)
{
    return fromPose(objectPose) * fromPose(shape.placement);
}

Eigen::Vector2d apply(const Transform2& t, const Eigen::Vector2d& p)
{
    return t.topLeftCorner<2, 2>() * p + t.topRightCorner<2, 1>();
}

/// The joint where segment k starts moved to `to`: the segment before ends there; a Bezier's
/// control point next to the joint moves with it, keeping the tangent's direction and length.
void movePathJoint(std::vector<PathSegment>& path, std::size_t k, const Eigen::Vector2d& to)
{
    const std::size_t n = path.size();
    const Eigen::Vector2d delta = to - path[k].from;
    PathSegment& after = path[k];
    PathSegment& before = path[(k + n - 1) % n];
    after.from = to;
    if (after.kind == PathSegmentKind::Bezier) {
        after.control1 += delta;
    }
    before.to = to;
    if (before.kind == PathSegmentKind::Bezier) {
        before.control2 += delta;
    }
}

} // namespace

std::vector<OutlineHandle> outlineHandles(const ObjectShape& shape, const Pose2& objectPose)
{
    std::vector<OutlineHandle> out;
    const Transform2 t = outlineFrame(shape, objectPose);
    auto add = [&](OutlineHandleRole role, const Eigen::Vector2d& local, int vertex = -1) {
        out.push_back({role, vertex, apply(t, local)});
    };
    switch (shape.kind) {
    case OutlineKind::None:
        break;
    case OutlineKind::Circle:
        add(OutlineHandleRole::Radius, {shape.radius, 0.0});
        break;
    case OutlineKind::Ellipse:
        add(OutlineHandleRole::SemiAxisX, {shape.semiAxisX, 0.0});
        add(OutlineHandleRole::SemiAxisY, {0.0, shape.semiAxisY});
        break;
    case OutlineKind::Stadium:
        add(OutlineHandleRole::Length, {0.5 * shape.length + shape.radius, 0.0});
        add(OutlineHandleRole::Radius, {0.0, shape.radius});
        break;
    case OutlineKind::RoundedPolygon:
        for (std::size_t k = 0; k < shape.vertices.size(); ++k) {
            add(OutlineHandleRole::Vertex, shape.vertices[k], static_cast<int>(k));
        }
        break;
    case OutlineKind::Path:
        for (std::size_t k = 0; k < shape.path.size(); ++k) {
            add(OutlineHandleRole::Vertex, shape.path[k].from, static_cast<int>(k));
        }
        break;
    }
    return out;
}

std::optional<ObjectShape> moveOutlineHandle(const ObjectShape& shape, const Pose2& objectPose, int index,
                                             const Eigen::Vector2d& target)
{
    const std::vector<OutlineHandle> handles = outlineHandles(shape, objectPose);
    if (index < 0 || index >= static_cast<int>(handles.size()) || !target.allFinite()) {
        return std::nullopt;
    }
    const Eigen::Vector2d local = apply(rigidInverse(outlineFrame(shape, objectPose)), target);
    const double along = std::max(std::abs(local.x()), minimumOutlineSize);
    const double across = std::max(std::abs(local.y()), minimumOutlineSize);
    ObjectShape out = shape;
    const OutlineHandle& h = handles[static_cast<std::size_t>(index)];
    switch (h.role) {
    case OutlineHandleRole::Radius:
        out.radius = shape.kind == OutlineKind::Stadium ? across : std::max(local.norm(), minimumOutlineSize);
        break;
    case OutlineHandleRole::SemiAxisX:
        out.semiAxisX = along;
        break;
    case OutlineHandleRole::SemiAxisY:
        out.semiAxisY = across;
        break;
    case OutlineHandleRole::Length:
        out.length = std::max(2.0 * (std::abs(local.x()) - shape.radius), minimumOutlineSize);
        break;
    case OutlineHandleRole::Vertex: {
        if (shape.kind == OutlineKind::Path) {
            movePathJoint(out.path, static_cast<std::size_t>(h.vertex), local);
            break; // validateObjectShape below refuses a path that crosses itself
        }
        const std::size_t n = out.vertices.size();
        const std::size_t k = static_cast<std::size_t>(h.vertex);
        out.vertices[k] = local;
        if ((local - out.vertices[(k + 1) % n]).norm() < minimumOutlineSize ||
            (local - out.vertices[(k + n - 1) % n]).norm() < minimumOutlineSize || !isSimplePolygon(out.vertices)) {
            return std::nullopt;
        }
        break;
    }
    }
    if (!validateObjectShape(out).empty()) {
        return std::nullopt;
    }
    return out;
}

namespace {

/// The rectangle of half-extents ex, ey with corners rounded by r, as lines and quarter arcs
/// counter-clockwise.
std::vector<PathSegment> roundedRectanglePath(double ex, double ey, double r)
{
    const double quarter = 0.5 * std::numbers::pi;
    const Eigen::Vector2d corners[4] = {{ex, -ey}, {ex, ey}, {-ex, ey}, {-ex, -ey}};
    const Eigen::Vector2d along[4] = {{0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}, {1.0, 0.0}};
    std::vector<PathSegment> path;
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d& previous = along[(k + 3) % 4];
        PathSegment arc;
        arc.kind = PathSegmentKind::Arc;
        arc.from = corners[k] - r * previous;
        arc.to = corners[k] + r * along[k];
        arc.sweep = quarter;
        PathSegment line;
        line.from = arc.to;
        line.to = corners[(k + 1) % 4] - r * along[k];
        path.push_back(arc);
        path.push_back(line);
    }
    return path;
}

/// The shape scaled about the outline frame's origin by s.
ObjectShape scaledShape(ObjectShape shape, double s)
{
    shape.radius *= s;
    shape.semiAxisX *= s;
    shape.semiAxisY *= s;
    shape.length *= s;
    for (Eigen::Vector2d& v : shape.vertices) {
        v *= s;
    }
    for (PathSegment& segment : shape.path) {
        segment.from *= s;
        segment.to *= s;
        segment.control1 *= s;
        segment.control2 *= s;
    }
    return shape;
}

/// The scale of `shape` (in the object frame) that puts the points on its outline in the least
/// squares sense, min sum sd(p)^2 over s: golden section on log s in [1/100, 100], the sum being
/// unimodal in s for points about a star-shaped outline. The shape itself without points.
ObjectShape fittedToPoints(const ObjectShape& shape, const std::vector<Eigen::Vector2d>& points)
{
    std::vector<Eigen::Vector2d> finite;
    for (const Eigen::Vector2d& p : points) {
        if (p.allFinite() && p.norm() > tolerances::fitPointFloor) {
            finite.push_back(p);
        }
    }
    if (finite.empty()) {
        return shape;
    }
    const auto cost = [&](double logScale) {
        const ObjectOutline outline(scaledShape(shape, std::exp(logScale)), Pose2{});
        double sum = 0.0;
        for (const Eigen::Vector2d& p : finite) {
            const double d = outline.signedDistance(p);
            sum += d * d;
        }
        return sum;
    };
    double lo = std::log(0.01);
    double hi = std::log(100.0);
    const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = hi - ratio * (hi - lo);
    double b = lo + ratio * (hi - lo);
    double fa = cost(a);
    double fb = cost(b);
    for (int i = 0; i < 90; ++i) {
        if (fa < fb) {
            hi = b;
            b = a;
            fb = fa;
            a = hi - ratio * (hi - lo);
            fa = cost(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + ratio * (hi - lo);
            fb = cost(b);
        }
    }
    const ObjectShape fitted = scaledShape(shape, std::exp(0.5 * (lo + hi)));
    return fitted;
}

} // namespace

ObjectShape outlineOfKind(const ObjectShape& shape, OutlineKind kind, const std::vector<Eigen::Vector2d>& points)
{
    if (kind == shape.kind) {
        return shape;
    }
    double ex = 0.0;
    double ey = 0.0;
    switch (shape.kind) {
    case OutlineKind::None:
        for (const Eigen::Vector2d& p : points) {
            if (p.allFinite()) {
                ex = std::max(ex, std::abs(p.x()));
                ey = std::max(ey, std::abs(p.y()));
            }
        }
        if (std::max(ex, ey) <= tolerances::extentFloor) {
            ex = ey = 0.02;
        }
        ex = std::max(ex, tolerances::extentFloor);
        ey = std::max(ey, tolerances::extentFloor);
        break;
    case OutlineKind::Circle:
        ex = ey = shape.radius;
        break;
    case OutlineKind::Ellipse:
        ex = shape.semiAxisX;
        ey = shape.semiAxisY;
        break;
    case OutlineKind::Stadium:
        ex = 0.5 * shape.length + shape.radius;
        ey = shape.radius;
        break;
    case OutlineKind::RoundedPolygon:
        for (const Eigen::Vector2d& v : shape.vertices) {
            ex = std::max(ex, std::abs(v.x()));
            ey = std::max(ey, std::abs(v.y()));
        }
        break;
    case OutlineKind::Path:
        for (const Eigen::Vector2d& v :
             ObjectOutline(ObjectShape{OutlineKind::Path, {}, 0, 0, 0, 0, {}, shape.path}, Pose2{})
                 .tessellate(tolerances::handleChord)) {
            ex = std::max(ex, std::abs(v.x()));
            ey = std::max(ey, std::abs(v.y()));
        }
        break;
    }
    ObjectShape out;
    out.kind = kind;
    out.placement = shape.kind == OutlineKind::None ? Pose2{} : shape.placement;
    switch (kind) {
    case OutlineKind::None:
        return ObjectShape{};
    case OutlineKind::Circle:
        out.radius = std::max(ex, ey);
        break;
    case OutlineKind::Ellipse:
        out.semiAxisX = ex;
        out.semiAxisY = ey;
        break;
    case OutlineKind::Stadium:
        if (ey > ex) {
            std::swap(ex, ey);
            out.placement.theta += 0.5 * std::numbers::pi;
        }
        out.radius = ey;
        out.length = std::max(2.0 * (ex - ey), minimumOutlineSize);
        break;
    case OutlineKind::RoundedPolygon:
        out.vertices = {{-ex, -ey}, {ex, -ey}, {ex, ey}, {-ex, ey}};
        out.radius = 0.2 * std::min(ex, ey);
        break;
    case OutlineKind::Path:
        out.path = roundedRectanglePath(ex, ey, 0.2 * std::min(ex, ey));
        break;
    }
    if (shape.kind == OutlineKind::None) {
        out = fittedToPoints(out, points);
    }
    return out;
}

ObjectShape outlineOfKindFor(const Grasp& grasp, OutlineKind kind)
{
    std::vector<Eigen::Vector2d> points;
    const Transform2 toObject = rigidInverse(fromPose(grasp.objectPose));
    for (const PlacedContact& c : placedContacts(grasp)) {
        points.push_back(toObject.topLeftCorner<2, 2>() * c.point() + toObject.topRightCorner<2, 1>());
    }
    return outlineOfKind(grasp.objectShape, kind, points);
}

} // namespace prehensile
