#pragma once

#include "geometry/BezierClosestPoint.h"
#include "geometry/Transform2.h"
#include "model/Grasp.h"
#include "model/ObjectShape.h"
#include "model/Tolerances.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// The outline point nearest a query point, in the base frame.
struct OutlinePoint {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();   ///< on the outline, m
    Eigen::Vector2d normal = Eigen::Vector2d::UnitX(); ///< outward unit normal of the outline at point
    double curvature = 0.0;      ///< kappa_o of the outline at point, 1/m (> 0 convex, < 0 concave)
    double signedDistance = 0.0; ///< of the query point: > 0 outside the object, < 0 inside, m
};

/// The object outline as geometry, placed in the base frame (object pose, then the outline's
/// placement in the object frame).
///
/// Circle, stadium and rounded polygon are exact chains of straight segments and circular arcs;
/// the ellipse is exact too (closest point by Eberly's robust root finder). Conventions:
/// - stadium: the end centres at (+-length/2, 0) of the outline frame, end radius `radius`;
/// - rounded polygon: the counter-clockwise vertices with every corner filleted by a circular
///   arc of radius `radius` tangent to both edges (convex corners: curvature +1/r, reflex
///   corners: -1/r); where the two tangent points would pass the middle of an edge the corner's
///   radius is reduced so that they meet there. A clockwise vertex list is reversed.
/// - path: its lines, arcs and cubic Beziers as pieces in order, counter-clockwise (a clockwise
///   path is reversed), with a sharp corner (radius 0) wherever the direction jumps at a joint.
///   Closest points on a Bezier are exact (BezierClosestPoint), its curvature
///   kappa = (x'y'' - y'x'') / |r'|^3 with its sign. Where the curvature jumps at a joint (a line
///   meeting an arc), a point whose nearest outline point is exactly the joint takes the curvature
///   of the piece that starts there: the one-sided value on the counter-clockwise side.
class ObjectOutline {
public:
    /// A piece of a segment-and-arc chain, in the outline frame, counter-clockwise along the outline.
    struct Piece {
        bool arc = false;
        bool bezier = false;                                ///< a cubic Bezier from a to b (path outlines)
        Eigen::Vector2d a = Eigen::Vector2d::Zero();        ///< segment start
        Eigen::Vector2d b = Eigen::Vector2d::Zero();        ///< segment end
        Eigen::Vector2d control1 = Eigen::Vector2d::Zero(); ///< Bezier: the control point after a
        Eigen::Vector2d control2 = Eigen::Vector2d::Zero(); ///< Bezier: the control point before b
        Eigen::Vector2d centre = Eigen::Vector2d::Zero();
        double radius = 0.0;
        double start = 0.0; ///< angle of the first arc point seen from the centre, rad
        double sweep = 0.0; ///< > 0: convex arc (counter-clockwise about the centre); < 0: concave
    };

    ObjectOutline() = default; ///< no outline
    ObjectOutline(const ObjectShape& shape, const Pose2& objectPose);
    explicit ObjectOutline(const Grasp& grasp) : ObjectOutline(grasp.objectShape, grasp.objectPose) {}

    bool empty() const { return kind_ == OutlineKind::None; }
    OutlineKind kind() const { return kind_; }
    /// Outline frame in the base frame.
    const Transform2& frame() const { return frame_; }
    /// True when the enclosed region is convex (every kind but a rounded polygon with a reflex
    /// corner, and a path that turns clockwise anywhere).
    bool convex() const { return convex_; }
    /// Radius of a disc about the outline-frame origin that holds the outline, m.
    double boundingRadius() const { return boundingRadius_; }

    /// Nearest outline point, its outward normal and curvature, and the signed distance of p.
    OutlinePoint closestPoint(const Eigen::Vector2d& p) const;
    double signedDistance(const Eigen::Vector2d& p) const { return closestPoint(p).signedDistance; }

    /// The outline as a counter-clockwise polygon in the base frame whose vertices lie on the
    /// outline and whose chords stray from it by at most chordTolerance (m). For drawing and
    /// collision.
    std::vector<Eigen::Vector2d> tessellate(double chordTolerance = tolerances::drawingChord) const;

    /// The outline traced counter-clockwise by a parameter t in [0, parameterEnd()): the integer
    /// part picks a piece (an ellipse has four quadrants), the fraction runs along it. The point
    /// carries its normal and curvature; signedDistance is 0. Sharp corners (radius 0) are pieces
    /// too, over which the normal turns, so the normal is continuous in t.
    OutlinePoint pointAt(double t) const;
    double parameterEnd() const { return kind_ == OutlineKind::Ellipse ? 4.0 : static_cast<double>(pieces_.size()); }

    /// The segment-and-arc chain in the outline frame (empty for an ellipse); a path's Beziers too.
    const std::vector<Piece>& pieces() const { return pieces_; }

private:
    /// Where a piece lies: within `radius` of `centre`, a point on it; and its two ends.
    struct PieceBound {
        Eigen::Vector2d centre = Eigen::Vector2d::Zero();
        double radius = 0.0;
        Eigen::Vector2d first = Eigen::Vector2d::Zero();
        Eigen::Vector2d last = Eigen::Vector2d::Zero();
    };
    void buildPath(const std::vector<PathSegment>& path); // PathOutline.cpp
    OutlinePoint closestOnPath(const Eigen::Vector2d& local) const;
    OutlinePoint closestOnPathPiece(std::size_t k, const Eigen::Vector2d& local) const;

    OutlineKind kind_ = OutlineKind::None;
    Transform2 frame_ = Transform2::Identity();
    double semiAxisX_ = 0.0;
    double semiAxisY_ = 0.0;
    bool convex_ = true;
    double boundingRadius_ = 0.0;
    std::vector<Piece> pieces_;
    std::vector<PieceBound> bounds_;                 ///< path: one per piece
    std::vector<BezierClosestPoint> bezierSearches_; ///< path: one per piece (empty but for Beziers)
};

namespace detail {
/// Closest point of one line or arc piece to p (outline frame), with its normal, curvature and
/// signed distance.
OutlinePoint closestOnPiece(const ObjectOutline::Piece& piece, const Eigen::Vector2d& p);
} // namespace detail

/// A Bezier piece as a path segment (the curve functions of model/PathCurve.h take one).
PathSegment bezierOf(const ObjectOutline::Piece& piece);

/// Closest point of the ellipse x^2/a^2 + y^2/b^2 = 1 to p (outline frame), with the outward
/// normal, curvature and signed distance (Eberly, "Distance from a point to an ellipse").
OutlinePoint closestPointOnEllipse(double a, double b, const Eigen::Vector2d& p);

} // namespace prehensile
