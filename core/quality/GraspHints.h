#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// Where the contact normals of a grasp meet (docs/analysis-views.md, "Hints"). The line through
/// each contact point along its normal carries that contact's normal force; when every contact
/// slides, those forces are all there is, and they exert no moment about a point all the lines
/// pass through.
struct NormalConcurrency {
    /// Every contact slides (no friction force anywhere), and there are at least two.
    bool allSliding = false;
    /// The lines meet at one point (within `tolerance`). For a grasp of a circle, its centre.
    bool concurrent = false;
    /// The lines are all parallel: they meet at infinity, and the contact forces have no
    /// component along `freeDirection`.
    bool parallel = false;
    /// The least-squares meeting point, object frame, m (when concurrent).
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    /// Unit vector across the parallel normals, object frame (when parallel).
    Eigen::Vector2d freeDirection = Eigen::Vector2d::Zero();
    /// The largest distance of a contact's normal line from the point, m.
    double largestMiss = 0.0;
    /// How far a line may miss the point and still count as through it, m: the verdict's relative
    /// wrench tolerance times the largest contact distance from the object origin, so that a force
    /// f along a line this close has a moment about the point below the moment the equilibrium
    /// test calls zero (VerdictTolerances::relativeWrench times the forces times that distance).
    double tolerance = 0.0;
    /// The point is the centre of the object's circular outline (to within `tolerance`).
    bool circleCentre = false;
};

/// The concurrency of the grasp's contact normals in its drawn configuration.
NormalConcurrency normalConcurrency(const Grasp& grasp);

enum class HintKind {
    Balance,           ///< not in equilibrium: balance the forces
    ConcurrentNormals, ///< sliding normals through one point: nothing resists turning about it
    MoveParameter,     ///< unstable: the parameter that moves lambda_1 most, and which way
    FreeMode           ///< marginal: the displacement nothing resists
};

/// "balance", "concurrent-normals", "move-parameter", "free-mode": the words of the CLI's JSON.
const char* hintKindName(HintKind kind);

/// Who reads the hint: each names its fix in its own words ("Balance Forces (Ctrl+B)",
/// "prehensile-cli balance", "prehensile.balance(grasp)").
enum class HintReader { Editor, CommandLine, Python };

/// One hint: what is wrong with the verdict, and what fixes it. Numbers in it are rounded to their
/// digits, lengths in mm.
struct GraspHint {
    HintKind kind = HintKind::Balance;
    std::string text;  ///< a sentence or two: why, and the fix
    std::string brief; ///< a few words for the status bar: "Balance Forces: Ctrl+B"
    /// MoveParameter: the parameter's path (parameterPath), its value (SI), which way to move it
    /// to raise lambda_1 (+1 raise, -1 lower: the sign of d lambda_1 / dp), and the relative
    /// sensitivity e = d ln lambda_1 / d ln p.
    std::string parameter;
    double value = 0.0;
    int direction = 0;
    double relative = 0.0;
    /// ConcurrentNormals and FreeMode: the point the object turns about, object frame, m, when the
    /// displacement is a turn.
    std::optional<Eigen::Vector2d> point;
    /// FreeMode and ConcurrentNormals: the displacement (x, y, zeta) nothing resists, unit, object frame.
    Eigen::Vector3d mode = Eigen::Vector3d::Zero();
};

/// The hints for the verdict of `analysis` (an analysis of `grasp`): none for a stable, unresolved
/// or degenerate grasp (its reason and problems say it all), else
///  - not in equilibrium (the forces do not balance): Balance;
///  - every contact sliding and their normals meeting at one point P, when turning about P is what
///    nothing resists (a circle's centre always; otherwise when it is the weakest mode of a
///    marginal or unstable grasp): ConcurrentNormals, with the fix (rolling or sticking contacts);
///  - unstable with lambda_1 < 0: MoveParameter, the top of rankSensitivities (needs the
///    sensitivities) and the way that raises lambda_1; when that is an object curvature kappa_o
///    (the object's shape), a second one for the top of the hand's own parameters;
///  - marginal: FreeMode, the weakest mode in words, unless ConcurrentNormals already names it.
/// Empty when the analysis does not belong to the grasp (another number of fingers).
std::vector<GraspHint> graspHints(const Grasp& grasp, const Analysis& analysis, HintReader reader);

/// A small displacement eps = (x, y, zeta) of the object frame in words, lengths in mm rounded to
/// 1e-3 of `size` (m): "turning about (12.3, -4) mm of the object frame", "turning about the
/// object origin", "sliding mostly along x", "sliding along (0.6, 0.8)".
std::string displacementWords(const Eigen::Vector3d& eps, double size);

} // namespace prehensile
