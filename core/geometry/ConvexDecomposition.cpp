#include "geometry/ConvexDecomposition.h"

#include "model/Tolerances.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <numbers>

namespace prehensile {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

/// Twice the signed area of triangle (a, b, c): > 0 when counter-clockwise.
double orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
    return cross(b - a, c - a);
}

double scaleOf(const Polygon2& p)
{
    double s = 0.0;
    for (const Eigen::Vector2d& v : p) {
        s = std::max(s, v.cwiseAbs().maxCoeff());
    }
    return s;
}

Eigen::Vector2d areaCentroid(const Polygon2& p)
{
    double area = 0.0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    const Eigen::Vector2d o = p.front();
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
        const double a = orientation(o, p[k], p[k + 1]);
        area += a;
        c += a * (o + p[k] + p[k + 1]) / 3.0;
    }
    return area != 0.0 ? Eigen::Vector2d(c / area) : o;
}

std::vector<Polygon2> fan(const Polygon2& polygon, int maxVertices)
{
    const Eigen::Vector2d centre = areaCentroid(polygon);
    const std::size_t n = polygon.size();
    const double maxSpan = 0.75 * std::numbers::pi;
    std::vector<Polygon2> pieces;
    std::size_t start = 0;
    while (start < n) {
        Polygon2 piece{centre, polygon[start]};
        const Eigen::Vector2d first = polygon[start] - centre;
        std::size_t end = start + 1;
        while (end <= n) {
            const Eigen::Vector2d next = polygon[end % n] - centre;
            const double span = std::atan2(cross(first, next), first.dot(next));
            const bool wide = span < 0.0 || span > maxSpan;
            if (piece.size() >= 3 && (wide || static_cast<int>(piece.size()) >= maxVertices)) {
                break;
            }
            piece.push_back(polygon[end % n]);
            ++end;
        }
        pieces.push_back(std::move(piece));
        start = end - 1;
        if (start + 1 >= n + 1 || end > n) {
            break;
        }
    }
    return pieces;
}

/// Ear clipping of a simple counter-clockwise polygon into counter-clockwise triangles.
std::vector<Polygon2> earClip(const Polygon2& polygon)
{
    const double eps = tolerances::areaRounding * scaleOf(polygon) * scaleOf(polygon);
    std::list<std::size_t> ring;
    for (std::size_t k = 0; k < polygon.size(); ++k) {
        ring.push_back(k);
    }
    auto nextOf = [&](std::list<std::size_t>::iterator it) {
        ++it;
        return it == ring.end() ? ring.begin() : it;
    };
    auto prevOf = [&](std::list<std::size_t>::iterator it) {
        return it == ring.begin() ? std::prev(ring.end()) : std::prev(it);
    };
    auto isEar = [&](std::list<std::size_t>::iterator it) {
        const Eigen::Vector2d& a = polygon[*prevOf(it)];
        const Eigen::Vector2d& b = polygon[*it];
        const Eigen::Vector2d& c = polygon[*nextOf(it)];
        if (orientation(a, b, c) <= eps) {
            return false;
        }
        // No other (reflex) vertex inside the triangle.
        for (auto other = ring.begin(); other != ring.end(); ++other) {
            if (other == it || other == prevOf(it) || other == nextOf(it)) {
                continue;
            }
            const Eigen::Vector2d& p = polygon[*other];
            const Eigen::Vector2d& pp = polygon[*prevOf(other)];
            const Eigen::Vector2d& pn = polygon[*nextOf(other)];
            if (orientation(pp, p, pn) > eps) {
                continue; // a convex vertex cannot be the only thing inside an ear
            }
            if (orientation(a, b, p) >= -eps && orientation(b, c, p) >= -eps && orientation(c, a, p) >= -eps) {
                return false;
            }
        }
        return true;
    };
    std::vector<Polygon2> triangles;
    auto it = ring.begin();
    std::size_t sinceLastEar = 0;
    while (ring.size() > 3) {
        if (isEar(it)) {
            triangles.push_back({polygon[*prevOf(it)], polygon[*it], polygon[*nextOf(it)]});
            const auto after = nextOf(it);
            ring.erase(it);
            it = prevOf(after);
            sinceLastEar = 0;
            continue;
        }
        it = nextOf(it);
        if (++sinceLastEar > ring.size()) {
            // Degenerate (collinear or self-touching) remainder: clip the next vertex anyway.
            triangles.push_back({polygon[*prevOf(it)], polygon[*it], polygon[*nextOf(it)]});
            const auto after = nextOf(it);
            ring.erase(it);
            it = after;
            sinceLastEar = 0;
        }
    }
    auto a = ring.begin();
    triangles.push_back({polygon[*a], polygon[*std::next(a)], polygon[*std::next(a, 2)]});
    return triangles;
}

/// The union of two convex pieces that share the edge (u, v) of `a` (as (v, u) in `b`), if convex
/// and no larger than maxVertices.
bool tryMerge(Polygon2& a, const Polygon2& b, int maxVertices, double eps)
{
    const std::size_t na = a.size();
    const std::size_t nb = b.size();
    if (static_cast<int>(na + nb) - 2 > maxVertices) {
        return false;
    }
    for (std::size_t i = 0; i < na; ++i) {
        const Eigen::Vector2d& u = a[i];
        const Eigen::Vector2d& v = a[(i + 1) % na];
        for (std::size_t j = 0; j < nb; ++j) {
            if (b[j] != v || b[(j + 1) % nb] != u) {
                continue;
            }
            // a from v round to u, then b's vertices after u up to before v.
            Polygon2 merged;
            for (std::size_t k = 0; k < na; ++k) {
                merged.push_back(a[(i + 1 + k) % na]);
            }
            for (std::size_t k = 2; k < nb; ++k) {
                merged.push_back(b[(j + k) % nb]);
            }
            const std::size_t n = merged.size();
            for (std::size_t k = 0; k < n; ++k) {
                if (orientation(merged[k], merged[(k + 1) % n], merged[(k + 2) % n]) < -eps) {
                    return false;
                }
            }
            a = std::move(merged);
            return true;
        }
    }
    return false;
}

} // namespace

bool isConvexPolygon(const Polygon2& polygon)
{
    const std::size_t n = polygon.size();
    const double eps = tolerances::areaRounding * scaleOf(polygon) * scaleOf(polygon);
    for (std::size_t k = 0; k < n; ++k) {
        if (orientation(polygon[k], polygon[(k + 1) % n], polygon[(k + 2) % n]) < -eps) {
            return false;
        }
    }
    return true;
}

std::vector<Polygon2> convexPieces(const Polygon2& polygon, int maxVertices)
{
    maxVertices = std::max(maxVertices, 4);
    if (polygon.size() < 3) {
        return {};
    }
    if (static_cast<int>(polygon.size()) <= maxVertices && isConvexPolygon(polygon)) {
        return {polygon};
    }
    if (isConvexPolygon(polygon)) {
        return fan(polygon, maxVertices);
    }
    const double eps = tolerances::areaRounding * scaleOf(polygon) * scaleOf(polygon);
    std::vector<Polygon2> pieces;
    for (Polygon2& t : earClip(polygon)) {
        if (!pieces.empty() && tryMerge(pieces.back(), t, maxVertices, eps)) {
            continue;
        }
        pieces.push_back(std::move(t));
    }
    return pieces;
}

} // namespace prehensile
