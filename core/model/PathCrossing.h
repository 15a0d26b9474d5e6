#pragma once
// Whether a closed path crosses or touches itself (the last check of pathFault, model/PathCurve.h):
// each segment as a polyline, and a sweep over the chords' boxes.

#include "model/ObjectShape.h"

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace prehensile {

/// Most chords in all that the crossing check draws: past it (a hostile path of thousands of
/// wild curves) the chord tolerance is coarsened by 4 until they fit.
inline constexpr long pathCrossingMostChords = 65536;

/// The polylines the crossing check uses, one per segment, each from the segment's start to the
/// next segment's start (joined exactly). Their chords stray from the path by at most
/// 1e-5 of the path's extent (the box of its ends and Bezier controls), coarsened only past
/// pathCrossingMostChords.
std::vector<std::vector<Eigen::Vector2d>> pathCrossingPolylines(const std::vector<PathSegment>& path);

/// The first two segments (i <= j, least i, then least j) whose polylines cross or touch; i == j:
/// a segment crossing itself. Chords that follow each other along the path may meet only at
/// their shared end, and not fold back onto each other there. A sweep in x over the chords' boxes
/// with an active set: O(c log c + k) for c chords and k pairs of boxes that overlap in x.
std::optional<std::pair<std::size_t, std::size_t>>
firstPathCrossing(const std::vector<std::vector<Eigen::Vector2d>>& lines);

/// Whether chord ci of polyline i and chord cj of polyline j ((i, ci) before (j, cj)) of a path
/// of n polylines follow each other along the path; lastI, lastJ: each polyline's last chord.
bool consecutiveChords(std::size_t n, std::size_t i, std::size_t ci, std::size_t lastI, std::size_t j, std::size_t cj,
                       std::size_t lastJ);

/// Whether the chords pq and rs meet. Chords that share an end point (`shared`: q == r or
/// p == s, consecutive along the path) may only fold back onto each other there.
bool pathChordsMeet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                    const Eigen::Vector2d& s, bool shared);

} // namespace prehensile
