#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace prehensile {

// The rules of a rounded-polygon outline's vertices, in the model: the validation of a grasp and
// the outline editing share them.

/// Whether the closed segments ab and cd share a point.
bool segmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d);

/// True when the closed polygon has at least 3 vertices, no two non-adjacent edges meet and
/// adjacent edges overlap nowhere but at their shared vertex.
bool isSimplePolygon(const std::vector<Eigen::Vector2d>& vertices);

/// Why a closed polygon is not simple: edge k runs from vertex k to vertex k + 1 (mod n).
/// first == second: edge `first` has zero length; otherwise the two edges meet (cross, touch, or
/// fold back onto each other). {0, 0} for fewer than 3 vertices.
struct PolygonFault {
    std::size_t first = 0;
    std::size_t second = 0;
};
std::optional<PolygonFault> polygonFault(const std::vector<Eigen::Vector2d>& vertices);

} // namespace prehensile
