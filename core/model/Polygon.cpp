#include "model/Polygon.h"

#include <algorithm>

namespace prehensile {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

} // namespace

/// Whether the closed segments ab and cd share a point.
bool segmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d)
{
    const double d1 = cross(b - a, c - a);
    const double d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c);
    const double d4 = cross(d - c, b - c);
    if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
        return true;
    }
    auto onSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r, double side) {
        return side == 0.0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
               std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
    };
    return onSegment(a, b, c, d1) || onSegment(a, b, d, d2) || onSegment(c, d, a, d3) || onSegment(c, d, b, d4);
}

std::optional<PolygonFault> polygonFault(const std::vector<Eigen::Vector2d>& vertices)
{
    const std::size_t n = vertices.size();
    if (n < 3) {
        return PolygonFault{0, 0};
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& a = vertices[i];
        const Eigen::Vector2d& b = vertices[(i + 1) % n];
        if (a == b) {
            return PolygonFault{i, i};
        }
        for (std::size_t j = i + 1; j < n; ++j) {
            const Eigen::Vector2d& c = vertices[j];
            const Eigen::Vector2d& d = vertices[(j + 1) % n];
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (!adjacent) {
                if (segmentsMeet(a, b, c, d)) {
                    return PolygonFault{i, j};
                }
                continue;
            }
            // Adjacent edges share one vertex; they may not fold back onto each other.
            const Eigen::Vector2d shared = j == i + 1 ? b : a;
            const Eigen::Vector2d p = j == i + 1 ? a : b;
            const Eigen::Vector2d q = j == i + 1 ? d : c;
            const Eigen::Vector2d u = p - shared;
            const Eigen::Vector2d w = q - shared;
            if (cross(u, w) == 0.0 && u.dot(w) > 0.0) {
                return PolygonFault{i, j};
            }
        }
    }
    return std::nullopt;
}

bool isSimplePolygon(const std::vector<Eigen::Vector2d>& vertices)
{
    return !polygonFault(vertices).has_value();
}

} // namespace prehensile
