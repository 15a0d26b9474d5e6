#pragma once

#include <Eigen/Core>
#include <vector>

namespace prehensile {

using Polygon2 = std::vector<Eigen::Vector2d>;

/// True when the counter-clockwise polygon has no reflex vertex (collinear vertices allowed).
bool isConvexPolygon(const Polygon2& polygon);

/// Splits a simple counter-clockwise polygon into convex counter-clockwise pieces of at most
/// maxVertices (>= 4) vertices whose union is the polygon.
///
/// A convex polygon becomes a fan about its centroid, each piece spanning less than 135 degrees
/// seen from it, so that every piece reaches deep into the polygon (a shallow penetration of a
/// piece's outer edges is then measured against those edges, not against a side of a thin
/// wedge). A non-convex one is ear-clipped into triangles, which are merged greedily with their
/// neighbours while the union stays convex and small enough (Hertel-Mehlhorn).
std::vector<Polygon2> convexPieces(const Polygon2& polygon, int maxVertices);

} // namespace prehensile
