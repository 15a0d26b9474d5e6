#pragma once

#include "model/Grasp.h"
#include "model/ObjectShape.h"
#include "model/Polygon.h"
#include "model/Pose2.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace prehensile {

/// What dragging an outline handle changes.
enum class OutlineHandleRole {
    Radius,    ///< circle radius; stadium end radius (handle on the flat side)
    SemiAxisX, ///< ellipse semi-axis along the outline's x
    SemiAxisY, ///< ellipse semi-axis along the outline's y
    Length,    ///< stadium: the distance between the end centres (handle at the +x tip)
    Vertex,    ///< one vertex of a rounded polygon
};

/// A point of the outline the user can drag to change its size or shape.
struct OutlineHandle {
    OutlineHandleRole role = OutlineHandleRole::Radius;
    int vertex = -1;                                 ///< the vertex index for Vertex, else -1
    Eigen::Vector2d point = Eigen::Vector2d::Zero(); ///< where the handle is drawn, base frame (m)
};

/// The handles of an outline placed by `objectPose` (none for OutlineKind::None):
/// circle: radius at +x; ellipse: semi-axes at +x and +y; stadium: length at the +x tip, radius
/// at +y; rounded polygon: every vertex.
std::vector<OutlineHandle> outlineHandles(const ObjectShape& shape, const Pose2& objectPose);

/// Smallest size a handle drag leaves (radius, semi-axis, stadium length), m.
inline constexpr double minimumOutlineSize = 1e-5;

/// The shape with handle `index` of outlineHandles() moved to `target` (base frame): a size
/// handle takes the distance of the target from the outline's centre along its axis (at least
/// minimumOutlineSize); a vertex goes to the target. Empty when the index does not exist or the
/// result would not be a valid outline (a polygon that crosses itself, encloses no area or has an
/// edge shorter than minimumOutlineSize).
std::optional<ObjectShape> moveOutlineHandle(const ObjectShape& shape, const Pose2& objectPose, int index,
                                             const Eigen::Vector2d& target);

/// An outline of `kind` that keeps the placement and the half-extents of `shape` in its frame
/// (a circle takes the larger half-extent, a stadium lies along the longer axis, a rounded
/// polygon is the bounding rectangle with corners rounded by a fifth of the shorter half-extent).
/// From no outline, the half-extents are those of `points` (the contact points, object frame)
/// about the object frame's origin, or 20 mm when they give nothing larger than 0.1 mm, and the
/// new outline is then scaled about its centre so that it touches the points: the least-squares
/// fit of its signed distances to them (a circle round contacts 25 mm from the origin gets a
/// radius of 25 mm).
ObjectShape outlineOfKind(const ObjectShape& shape, OutlineKind kind, const std::vector<Eigen::Vector2d>& points);

/// outlineOfKind with the grasp's contact points: what the editor and scripts use.
ObjectShape outlineOfKindFor(const Grasp& grasp, OutlineKind kind);

} // namespace prehensile
