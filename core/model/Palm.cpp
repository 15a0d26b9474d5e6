#include "model/Palm.h"

#include <algorithm>
#include <limits>

namespace prehensile {

double distanceToPalm(const Palm& palm, const Eigen::Vector2d& point)
{
    const std::size_t n = palm.points.size();
    if (n == 0) {
        return std::numeric_limits<double>::infinity();
    }
    double nearest = (point - palm.points.front()).norm();
    const std::size_t segments = palm.closed && n > 2 ? n : n - 1;
    for (std::size_t k = 0; k < segments; ++k) {
        const Eigen::Vector2d& a = palm.points[k];
        const Eigen::Vector2d& b = palm.points[(k + 1) % n];
        const Eigen::Vector2d ab = b - a;
        const double length2 = ab.squaredNorm();
        const double t = length2 > 0.0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
        nearest = std::min(nearest, (point - (a + t * ab)).norm());
    }
    return std::max(0.0, nearest - 0.5 * palm.thickness);
}

} // namespace prehensile
