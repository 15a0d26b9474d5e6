#pragma once

#include "model/Pose2.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

enum class OutlineKind { None, Circle, Ellipse, Stadium, RoundedPolygon, Path };

enum class PathSegmentKind { Line, Arc, Bezier };

/// One segment of a `path` outline, in the outline frame (m). Each segment starts where the one
/// before it ends (`from` of segment k + 1 is `to` of segment k, the last one's `to` is the first
/// one's `from`): the path is closed.
struct PathSegment {
    PathSegmentKind kind = PathSegmentKind::Line;
    Eigen::Vector2d from = Eigen::Vector2d::Zero();
    Eigen::Vector2d to = Eigen::Vector2d::Zero();
    /// Arc: the angle it turns through from `from` to `to`, rad, |sweep| < 2 pi; > 0 turns
    /// counter-clockwise about its centre (DXF's bulge is tan(sweep / 4)).
    double sweep = 0.0;
    Eigen::Vector2d control1 = Eigen::Vector2d::Zero(); ///< cubic Bezier: the control point after `from`
    Eigen::Vector2d control2 = Eigen::Vector2d::Zero(); ///< cubic Bezier: the control point before `to`

    friend bool operator==(const PathSegment& a, const PathSegment& b)
    {
        return a.kind == b.kind && a.from == b.from && a.to == b.to && a.sweep == b.sweep && a.control1 == b.control1 &&
               a.control2 == b.control2;
    }
};

/// The outline of the grasped object, placed in the object frame. Used for drawing and layout
/// checks; the stiffness analysis needs only the local curvatures at the contacts.
struct ObjectShape {
    OutlineKind kind = OutlineKind::None;
    Pose2 placement;                       ///< outline frame in the object frame
    double radius = 0.0;                   ///< circle radius; stadium end radius; polygon corner radius (m)
    double semiAxisX = 0.0;                ///< ellipse semi-axis along x (m)
    double semiAxisY = 0.0;                ///< ellipse semi-axis along y (m)
    double length = 0.0;                   ///< stadium: distance between the two end centres (m)
    std::vector<Eigen::Vector2d> vertices; ///< rounded polygon, counter-clockwise (m)
    std::vector<PathSegment> path;         ///< path: the closed chain of segments, either way round

    friend bool operator==(const ObjectShape& a, const ObjectShape& b)
    {
        return a.kind == b.kind && a.placement == b.placement && a.radius == b.radius && a.semiAxisX == b.semiAxisX &&
               a.semiAxisY == b.semiAxisY && a.length == b.length && a.vertices == b.vertices && a.path == b.path;
    }
};

} // namespace prehensile
