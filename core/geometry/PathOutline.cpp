// The `path` outline kind of ObjectOutline: its pieces, their bounds, and the closest point.
#include "geometry/ObjectOutline.h"
#include "model/Tolerances.h"

#include "model/PathCurve.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace prehensile {

namespace {

using Piece = ObjectOutline::Piece;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d rightOf(const Eigen::Vector2d& d)
{
    return {d.y(), -d.x()};
}

/// Two points this close (m) are one: a piece's end and the next one's start, computed apart.
constexpr double jointTolerance = 1e-13;

Piece pieceOf(const PathSegment& s)
{
    Piece p;
    p.a = s.from;
    p.b = s.to;
    if (s.kind == PathSegmentKind::Arc) {
        const ArcCircle c = arcCircle(s);
        p.arc = true;
        p.centre = c.centre;
        p.radius = c.radius;
        p.start = c.start;
        p.sweep = c.sweep;
    } else if (s.kind == PathSegmentKind::Bezier) {
        p.bezier = true;
        p.control1 = s.control1;
        p.control2 = s.control2;
    }
    return p;
}

/// A sharp corner at `at` where the direction turns from e1 to e2: a piece of radius 0 over which
/// the normal turns (as a rounded polygon's corner of radius 0).
Piece corner(const Eigen::Vector2d& at, const Eigen::Vector2d& e1, double turn)
{
    Piece p;
    p.arc = true;
    p.a = p.b = p.centre = at;
    const Eigen::Vector2d radial = turn >= 0.0 ? rightOf(e1) : Eigen::Vector2d(-rightOf(e1));
    p.start = std::atan2(radial.y(), radial.x());
    p.sweep = turn;
    return p;
}

/// Whether the Bezier turns clockwise anywhere (sampled finely: x'y'' - y'x'' is a cubic in t).
bool turnsClockwise(const PathSegment& s)
{
    constexpr int samples = 64;
    for (int k = 0; k <= samples; ++k) {
        const double t = static_cast<double>(k) / samples;
        const Eigen::Vector2d d1 = bezierFirst(s, t);
        const Eigen::Vector2d d2 = bezierSecond(s, t);
        if (cross(d1, d2) < -tolerances::rounding * d1.norm() * d2.norm()) {
            return true;
        }
    }
    return false;
}

} // namespace

PathSegment bezierOf(const ObjectOutline::Piece& piece)
{
    PathSegment s;
    s.kind = PathSegmentKind::Bezier;
    s.from = piece.a;
    s.to = piece.b;
    s.control1 = piece.control1;
    s.control2 = piece.control2;
    return s;
}

void ObjectOutline::buildPath(const std::vector<PathSegment>& input)
{
    if (input.empty()) {
        return;
    }
    std::vector<PathSegment> path = pathTwiceArea(input) < 0.0 ? reversedPath(input) : input;
    // Joined exactly: each segment starts where the one before it ends.
    for (std::size_t k = 1; k < path.size(); ++k) {
        path[k].from = path[k - 1].to;
    }
    path.front().from = path.back().to;
    convex_ = true;
    for (std::size_t k = 0; k < path.size(); ++k) {
        const PathSegment& s = path[k];
        pieces_.push_back(pieceOf(s));
        convex_ = convex_ && !(s.kind == PathSegmentKind::Arc && s.sweep < 0.0) &&
                  !(s.kind == PathSegmentKind::Bezier && turnsClockwise(s));
        const Eigen::Vector2d e1 = endTangent(s);
        const Eigen::Vector2d e2 = startTangent(path[(k + 1) % path.size()]);
        const double turn = std::atan2(cross(e1, e2), e1.dot(e2));
        if (std::abs(turn) > tolerances::straightTurn) {
            pieces_.push_back(corner(s.to, e1.normalized(), turn));
            convex_ = convex_ && turn > 0.0;
        }
    }
    bounds_.reserve(pieces_.size());
    bezierSearches_.resize(pieces_.size());
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
        const Piece& piece = pieces_[k];
        PieceBound bound;
        bound.first = piece.a;
        bound.last = piece.b;
        if (piece.bezier) {
            const PathSegment curve = bezierOf(piece);
            bezierSearches_[k] = BezierClosestPoint(curve);
            bound.centre = bezierPoint(curve, 0.5);
            for (const Eigen::Vector2d& q : {piece.a, piece.b, piece.control1, piece.control2}) {
                bound.radius = std::max(bound.radius, (q - bound.centre).norm());
            }
        } else if (piece.arc) {
            // The middle of the arc; every point of it lies within the chord to an end of it.
            const double middle = piece.start + 0.5 * piece.sweep;
            bound.centre = piece.centre + piece.radius * Eigen::Vector2d(std::cos(middle), std::sin(middle));
            bound.radius = (piece.a - bound.centre).norm();
        } else {
            bound.centre = 0.5 * (piece.a + piece.b);
            bound.radius = 0.5 * (piece.b - piece.a).norm();
        }
        boundingRadius_ = std::max(boundingRadius_, bound.centre.norm() + bound.radius);
        bounds_.push_back(bound);
    }
}

OutlinePoint ObjectOutline::closestOnPathPiece(std::size_t k, const Eigen::Vector2d& local) const
{
    const Piece& piece = pieces_[k];
    if (!piece.bezier) {
        return detail::closestOnPiece(piece, local);
    }
    const PathSegment curve = bezierOf(piece);
    const BezierClosestPoint::Nearest nearest = bezierSearches_[k].nearest(local);
    OutlinePoint out;
    const Eigen::Vector2d first = bezierFirst(curve, nearest.t);
    out.point = bezierPoint(curve, nearest.t);
    out.normal = rightOf(first).normalized();
    out.curvature = signedCurvature(first, bezierSecond(curve, nearest.t));
    const double distance = (local - out.point).norm();
    out.signedDistance = (local - out.point).dot(out.normal) < 0.0 ? -distance : distance;
    return out;
}

OutlinePoint ObjectOutline::closestOnPath(const Eigen::Vector2d& local) const
{
    // The piece whose bounding centre (a point on it) is nearest bounds the distance; a piece
    // whose disc lies farther than the best distance so far cannot hold the nearest point.
    const std::size_t n = pieces_.size();
    std::size_t first = 0;
    double firstD2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
        const double d2 = (bounds_[k].centre - local).squaredNorm();
        if (d2 < firstD2) {
            firstD2 = d2;
            first = k;
        }
    }
    std::size_t bestIndex = first;
    OutlinePoint best = closestOnPathPiece(first, local);
    double bestDistance = std::abs(best.signedDistance);
    for (std::size_t k = 0; k < n; ++k) {
        if (k == first) {
            continue;
        }
        const double reach = bestDistance + bounds_[k].radius;
        if ((bounds_[k].centre - local).squaredNorm() > reach * reach) {
            continue;
        }
        const OutlinePoint c = closestOnPathPiece(k, local);
        // Ties go to the earlier piece, so that a joint belongs to the piece that starts there
        // (fixed below).
        if (std::abs(c.signedDistance) < bestDistance ||
            (std::abs(c.signedDistance) == bestDistance && k < bestIndex)) {
            bestDistance = std::abs(c.signedDistance);
            best = c;
            bestIndex = k;
        }
    }
    // At the end of its piece the nearest point is the next piece's start: the one-sided values of
    // the piece that starts there (counter-clockwise). Twice, past a sharp corner's piece.
    for (int step = 0; step < 2; ++step) {
        const Piece& at = pieces_[bestIndex];
        const bool sharpCorner = at.arc && at.radius == 0.0;
        // Off the outline at a sharp corner the corner's own normal (between its edges') holds.
        if ((best.point - bounds_[bestIndex].last).norm() > jointTolerance ||
            (sharpCorner && bestDistance > jointTolerance)) {
            break;
        }
        const std::size_t next = (bestIndex + 1) % n;
        const OutlinePoint c = closestOnPathPiece(next, local);
        if ((c.point - bounds_[next].first).norm() > jointTolerance ||
            std::abs(c.signedDistance) > bestDistance + jointTolerance) {
            break;
        }
        best = c;
        bestIndex = next;
        bestDistance = std::abs(c.signedDistance);
    }
    return best;
}

} // namespace prehensile
