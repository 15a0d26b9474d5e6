#pragma once
// The geometry of one segment of a `path` outline (model/ObjectShape.h): points, derivatives and
// polylines of lines, circular arcs and cubic Beziers, in the outline frame. Shared by the
// validation of a path (here in the model) and the outline geometry (geometry/ObjectOutline).

#include "model/ObjectShape.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// An arc segment's circle: centre, radius, the angle of `from` seen from the centre, the sweep.
struct ArcCircle {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0.0;
    double start = 0.0;
    double sweep = 0.0;
};
ArcCircle arcCircle(const PathSegment& arc);

/// A cubic Bezier segment at t in [0, 1]: the point, the first and the second derivative in t.
Eigen::Vector2d bezierPoint(const PathSegment& s, double t);
Eigen::Vector2d bezierFirst(const PathSegment& s, double t);
Eigen::Vector2d bezierSecond(const PathSegment& s, double t);

/// Signed curvature of a curve with derivatives r', r'': kappa = (x' y'' - y' x'') / |r'|^3
/// (> 0 turning counter-clockwise).
double signedCurvature(const Eigen::Vector2d& first, const Eigen::Vector2d& second);

/// The direction of travel at the start and at the end of a segment (not normalised; zero for a
/// segment of no length).
Eigen::Vector2d startTangent(const PathSegment& s);
Eigen::Vector2d endTangent(const PathSegment& s);

/// How many equal steps (in t, or in angle for an arc) keep every chord of the segment within
/// `tolerance` (m) of it; at least 1, at most 4096.
int segmentSteps(const PathSegment& s, double tolerance);

/// The segment as a polyline from `from` to `to` (both included) whose chords stray from it by at
/// most `tolerance` (m), with at most 4096 chords.
std::vector<Eigen::Vector2d> segmentPolyline(const PathSegment& s, double tolerance);

/// Twice the signed area the closed path encloses (> 0: counter-clockwise), exact for every kind.
double pathTwiceArea(const std::vector<PathSegment>& path);

/// The same path run the other way round (segments reversed, ends, controls and sweeps swapped).
std::vector<PathSegment> reversedPath(const std::vector<PathSegment>& path);

/// Two consecutive segments' ends may differ by this much (m) and still be one point: rounding of
/// a drawing's coordinates, far below any feature of a grasped object.
inline constexpr double pathJoinTolerance = 1e-9;

/// What is wrong with a path. A fault of one segment (`first`) says what in words ("a line of no
/// length, ..."); an open or crossing path names both segments ("segment 3 crosses segment 7").
/// Checked in order:
/// too few segments, non-finite numbers, a segment of no length or an arc of no (or a full) turn,
/// a cusp in a Bezier (its velocity vanishes), an open path (a segment's end is not the next one's
/// start), the path crossing or touching itself. `first` names the segment the message starts
/// with; `second` the other one of a crossing (or -1).
struct PathFault {
    int first = 0;
    int second = -1;
    std::string message;
};
std::optional<PathFault> pathFault(const std::vector<PathSegment>& path);

} // namespace prehensile
