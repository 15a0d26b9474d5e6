#include "geometry/ObjectOutline.h"

#include "model/PathCurve.h"
#include "model/Tolerances.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace prehensile {

namespace {

constexpr double twoPi = 2.0 * std::numbers::pi;

using Piece = ObjectOutline::Piece;

Eigen::Vector2d direction(double angle)
{
    return {std::cos(angle), std::sin(angle)};
}

/// Right-hand normal of a direction: the outward normal of a counter-clockwise edge.
Eigen::Vector2d rightOf(const Eigen::Vector2d& d)
{
    return {d.y(), -d.x()};
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

Piece segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    Piece p;
    p.a = a;
    p.b = b;
    return p;
}

Piece arc(const Eigen::Vector2d& centre, double radius, double start, double sweep)
{
    Piece p;
    p.arc = true;
    p.centre = centre;
    p.radius = radius;
    p.start = start;
    p.sweep = sweep;
    return p;
}

std::vector<Piece> stadiumPieces(double halfLength, double r)
{
    std::vector<Piece> pieces;
    const double pi = std::numbers::pi;
    if (halfLength > 0.0) {
        pieces.push_back(segment({-halfLength, -r}, {halfLength, -r}));
    }
    pieces.push_back(arc({halfLength, 0.0}, r, -pi / 2.0, pi));
    if (halfLength > 0.0) {
        pieces.push_back(segment({halfLength, r}, {-halfLength, r}));
    }
    pieces.push_back(arc({-halfLength, 0.0}, r, pi / 2.0, pi));
    return pieces;
}

/// Fillets every corner of a counter-clockwise polygon; returns whether all corners are convex.
bool roundedPolygonPieces(std::vector<Eigen::Vector2d> v, double radius, std::vector<Piece>& pieces)
{
    // Drop repeated vertices, make the order counter-clockwise.
    v.erase(std::unique(v.begin(), v.end()), v.end());
    while (v.size() > 1 && v.front() == v.back()) {
        v.pop_back();
    }
    const std::size_t n = v.size();
    if (n < 3) {
        return true;
    }
    double area = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        area += cross(v[k], v[(k + 1) % n]);
    }
    if (area < 0.0) {
        std::reverse(v.begin(), v.end());
    }
    bool convex = true;
    std::vector<Eigen::Vector2d> tangentIn(n);
    std::vector<Eigen::Vector2d> tangentOut(n);
    std::vector<Piece> corners(n);
    for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector2d& prev = v[(k + n - 1) % n];
        const Eigen::Vector2d& cur = v[k];
        const Eigen::Vector2d& next = v[(k + 1) % n];
        const Eigen::Vector2d e1 = (cur - prev).normalized();
        const Eigen::Vector2d e2 = (next - cur).normalized();
        const double turn = std::atan2(cross(e1, e2), e1.dot(e2)); // > 0: convex corner
        convex = convex && turn >= 0.0;
        const double halfTan = std::tan(0.5 * std::abs(turn));
        double r = radius;
        double cut = r * halfTan;
        const double maxCut = 0.5 * std::min((cur - prev).norm(), (next - cur).norm());
        if (cut > maxCut) {
            cut = maxCut;
            r = halfTan > 0.0 ? cut / halfTan : 0.0;
        }
        tangentIn[k] = cur - cut * e1;
        tangentOut[k] = cur + cut * e2;
        const Eigen::Vector2d inward(-e1.y(), e1.x());
        const double sign = turn >= 0.0 ? 1.0 : -1.0;
        // Convex: centre inside, first radial = outward edge normal; reflex: centre outside.
        const Eigen::Vector2d centre = tangentIn[k] + sign * r * inward;
        const Eigen::Vector2d firstRadial = -sign * inward;
        corners[k] = arc(centre, r, std::atan2(firstRadial.y(), firstRadial.x()), turn);
    }
    for (std::size_t k = 0; k < n; ++k) {
        pieces.push_back(corners[k]);
        const std::size_t next = (k + 1) % n;
        if ((tangentIn[next] - tangentOut[k]).squaredNorm() > 0.0) {
            pieces.push_back(segment(tangentOut[k], tangentIn[next]));
        }
    }
    return convex;
}

/// Number of chords for an arc of the given radius and angle so that each strays from the arc
/// by at most tolerance (sagitta r (1 - cos(d/2))).
int arcChords(double radius, double angle, double tolerance)
{
    if (radius <= tolerance || angle <= 0.0) {
        return 1;
    }
    const double step = 2.0 * std::acos(1.0 - tolerance / radius);
    // Clamped as a double: for a radius so large that step rounds to 0 the count is infinite,
    // and converting that to int would be undefined.
    const double chords = std::ceil(angle / step);
    return chords >= 4096.0 ? 4096 : std::max(1, static_cast<int>(chords));
}

} // namespace

namespace detail {

/// Closest point of one piece to p (outline frame): point, outward normal, curvature, distance.
OutlinePoint closestOnPiece(const ObjectOutline::Piece& piece, const Eigen::Vector2d& p)
{
    OutlinePoint out;
    if (!piece.arc) {
        const Eigen::Vector2d d = piece.b - piece.a;
        const double length2 = d.squaredNorm();
        const double t = length2 > 0.0 ? std::clamp((p - piece.a).dot(d) / length2, 0.0, 1.0) : 0.0;
        out.point = piece.a + t * d;
        out.normal = length2 > 0.0 ? rightOf(d).normalized() : Eigen::Vector2d::UnitX();
        out.curvature = 0.0;
    } else {
        const double sign = piece.sweep >= 0.0 ? 1.0 : -1.0;
        const Eigen::Vector2d r = p - piece.centre;
        double angle = piece.start;
        const bool wholeCircle = std::abs(piece.sweep) >= twoPi && r.squaredNorm() > 0.0;
        if (!wholeCircle && r.squaredNorm() > 0.0) {
            const double theta = std::atan2(r.y(), r.x());
            // Angle travelled from the start in the direction of the sweep, in [0, 2 pi).
            double along = std::fmod(sign * (theta - piece.start), twoPi);
            if (along < 0.0) {
                along += twoPi;
            }
            const double span = std::abs(piece.sweep);
            if (along <= span) {
                angle = theta;
            } else {
                // Past the end: the nearer end point.
                const Eigen::Vector2d first = piece.centre + piece.radius * direction(piece.start);
                const Eigen::Vector2d last = piece.centre + piece.radius * direction(piece.start + piece.sweep);
                angle = (p - first).squaredNorm() <= (p - last).squaredNorm() ? piece.start : piece.start + piece.sweep;
            }
        }
        // A whole circle: the nearest point is along r, no angle needed.
        const Eigen::Vector2d u = wholeCircle ? Eigen::Vector2d(r.normalized()) : direction(angle);
        out.point = piece.centre + piece.radius * u;
        out.normal = sign * u;
        out.curvature = piece.radius > 0.0 ? sign / piece.radius : 0.0;
    }
    const double distance = (p - out.point).norm();
    out.signedDistance = (p - out.point).dot(out.normal) < 0.0 ? -distance : distance;
    return out;
}

} // namespace detail

ObjectOutline::ObjectOutline(const ObjectShape& shape, const Pose2& objectPose)
    : kind_(shape.kind), frame_(fromPose(objectPose) * fromPose(shape.placement))
{
    switch (shape.kind) {
    case OutlineKind::None:
        break;
    case OutlineKind::Circle:
        pieces_.push_back(arc({0.0, 0.0}, shape.radius, 0.0, twoPi));
        boundingRadius_ = shape.radius;
        break;
    case OutlineKind::Ellipse:
        semiAxisX_ = shape.semiAxisX;
        semiAxisY_ = shape.semiAxisY;
        boundingRadius_ = std::max(semiAxisX_, semiAxisY_);
        break;
    case OutlineKind::Stadium:
        pieces_ = stadiumPieces(0.5 * shape.length, shape.radius);
        boundingRadius_ = 0.5 * shape.length + shape.radius;
        break;
    case OutlineKind::RoundedPolygon:
        convex_ = roundedPolygonPieces(shape.vertices, shape.radius, pieces_);
        for (const Eigen::Vector2d& v : shape.vertices) {
            boundingRadius_ = std::max(boundingRadius_, v.norm());
        }
        if (pieces_.empty()) {
            kind_ = OutlineKind::None; // fewer than three distinct vertices: no outline
        }
        break;
    case OutlineKind::Path:
        buildPath(shape.path);
        if (pieces_.empty()) {
            kind_ = OutlineKind::None;
        }
        break;
    }
}

OutlinePoint ObjectOutline::closestPoint(const Eigen::Vector2d& p) const
{
    const Eigen::Matrix2d r = frame_.topLeftCorner<2, 2>();
    const Eigen::Vector2d o = frame_.topRightCorner<2, 1>();
    const Eigen::Vector2d local = r.transpose() * (p - o);
    OutlinePoint best;
    if (kind_ == OutlineKind::Ellipse) {
        best = closestPointOnEllipse(semiAxisX_, semiAxisY_, local);
    } else if (kind_ == OutlineKind::Path) {
        best = closestOnPath(local);
    } else {
        double bestDistance = std::numeric_limits<double>::infinity();
        for (const Piece& piece : pieces_) {
            const OutlinePoint c = detail::closestOnPiece(piece, local);
            if (std::abs(c.signedDistance) < bestDistance) {
                bestDistance = std::abs(c.signedDistance);
                best = c;
            }
        }
    }
    best.point = r * best.point + o;
    best.normal = r * best.normal;
    return best;
}

OutlinePoint ObjectOutline::pointAt(double t) const
{
    OutlinePoint local;
    const double end = parameterEnd();
    if (end <= 0.0) {
        return local;
    }
    t = std::fmod(t, end);
    if (t < 0.0) {
        t += end;
    }
    if (kind_ == OutlineKind::Ellipse) {
        const double a = semiAxisX_;
        const double b = semiAxisY_;
        const double angle = 0.5 * std::numbers::pi * t;
        local.point = {a * std::cos(angle), b * std::sin(angle)};
        const Eigen::Vector2d gradient(local.point.x() / (a * a), local.point.y() / (b * b));
        local.normal = gradient.normalized();
        local.curvature = 1.0 / (a * a * b * b * std::pow(gradient.squaredNorm(), 1.5));
    } else {
        const std::size_t index = std::min(static_cast<std::size_t>(t), pieces_.size() - 1);
        const double u = t - static_cast<double>(index);
        const Piece& piece = pieces_[index];
        if (piece.bezier) {
            const PathSegment curve = bezierOf(piece);
            const Eigen::Vector2d first = bezierFirst(curve, u);
            local.point = bezierPoint(curve, u);
            local.normal = rightOf(first).normalized();
            local.curvature = signedCurvature(first, bezierSecond(curve, u));
        } else if (piece.arc) {
            const double sign = piece.sweep >= 0.0 ? 1.0 : -1.0;
            const Eigen::Vector2d radial = direction(piece.start + u * piece.sweep);
            local.point = piece.centre + piece.radius * radial;
            local.normal = sign * radial;
            local.curvature = piece.radius > 0.0 ? sign / piece.radius : 0.0;
        } else {
            local.point = piece.a + u * (piece.b - piece.a);
            local.normal = rightOf(piece.b - piece.a).normalized();
        }
    }
    const Eigen::Matrix2d r = frame_.topLeftCorner<2, 2>();
    local.point = r * local.point + frame_.topRightCorner<2, 1>();
    local.normal = r * local.normal;
    return local;
}

std::vector<Eigen::Vector2d> ObjectOutline::tessellate(double chordTolerance) const
{
    std::vector<Eigen::Vector2d> local;
    if (kind_ == OutlineKind::Ellipse) {
        // Uniform in the parameter t: a chord of dt strays by <= max(a, b) dt^2 / 8.
        const double a = semiAxisX_;
        const double b = semiAxisY_;
        const double step = std::sqrt(8.0 * chordTolerance / std::max(a, b));
        const int n = std::clamp(static_cast<int>(std::ceil(twoPi / step)), 16, 8192);
        local.reserve(static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k) {
            const double t = twoPi * k / n;
            local.emplace_back(a * std::cos(t), b * std::sin(t));
        }
    } else {
        for (const Piece& piece : pieces_) {
            if (piece.bezier) {
                // The curve's points from its start, without its end (segmentSteps: within the tolerance).
                const PathSegment curve = bezierOf(piece);
                const int n = segmentSteps(curve, chordTolerance);
                for (int k = 0; k < n; ++k) {
                    local.push_back(bezierPoint(curve, static_cast<double>(k) / n));
                }
                continue;
            }
            if (!piece.arc) {
                local.push_back(piece.a);
                continue;
            }
            const bool full = std::abs(piece.sweep) >= twoPi;
            int n = arcChords(piece.radius, std::abs(piece.sweep), chordTolerance);
            if (full) {
                n = std::max(n, 16);
            }
            // The arc's points from its start, without its end (the next piece starts there).
            for (int k = 0; k < n; ++k) {
                local.push_back(piece.centre + piece.radius * direction(piece.start + piece.sweep * k / n));
            }
        }
    }
    std::vector<Eigen::Vector2d> out;
    out.reserve(local.size());
    const Eigen::Matrix2d r = frame_.topLeftCorner<2, 2>();
    const Eigen::Vector2d o = frame_.topRightCorner<2, 1>();
    for (const Eigen::Vector2d& p : local) {
        const Eigen::Vector2d q = r * p + o;
        if (out.empty() || (q - out.back()).squaredNorm() > tolerances::samePointSquared) {
            out.push_back(q);
        }
    }
    while (out.size() > 1 && (out.front() - out.back()).squaredNorm() <= tolerances::samePointSquared) {
        out.pop_back();
    }
    return out;
}

} // namespace prehensile
