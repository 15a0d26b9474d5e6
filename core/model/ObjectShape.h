#pragma once

#include "model/Pose2.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

enum class OutlineKind { None, Circle, Ellipse, Stadium, RoundedPolygon };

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

    friend bool operator==(const ObjectShape& a, const ObjectShape& b)
    {
        return a.kind == b.kind && a.placement == b.placement && a.radius == b.radius && a.semiAxisX == b.semiAxisX &&
               a.semiAxisY == b.semiAxisY && a.length == b.length && a.vertices == b.vertices;
    }
};

} // namespace prehensile
