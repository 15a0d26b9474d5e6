#pragma once

#include "design/Optimise.h"
#include "mechanics/Analysis.h"
#include "model/Grasp.h"
#include "model/Pose2.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// Most candidates one plan may close and analyse.
inline constexpr int maxPlanCandidates = 100000;

/// How the planner searches (docs/design.md, "Planning a grasp"). The search runs over the object's
/// pose in the base frame (the hand's frame, where the palm is) and the squeeze, in a box round
/// the grasp's own pose.
struct PlanOptions {
    DesignObjective objective = DesignObjective::LambdaMin;
    /// Candidates closed and analysed in all, the grasp's own pose among them.
    int candidates = 200;
    /// The box searched, as offsets from the grasp's object pose: x and y in m, theta in rad;
    /// lowerOffset <= 0 <= upperOffset is not required (a box beside the pose is allowed), an
    /// axis whose two bounds are equal is not searched.
    Pose2 lowerOffset{-0.005, -0.005, -0.5235987755982988};
    Pose2 upperOffset{0.005, 0.005, 0.5235987755982988};
    /// The squeeze searched, N (the total of the normal forces closeHand scales to); nothing: the
    /// grasp's own total, not searched.
    std::optional<double> squeezeLower;
    std::optional<double> squeezeUpper;
    /// Shifts the sampling of the box (a Cranley-Patterson rotation of its Halton points); the
    /// same seed gives the same plan.
    std::uint32_t seed = 1;
    /// Worker threads; 0: one per hardware thread. The plan does not depend on it.
    int threads = 0;
    /// Closed grasps kept, of the best distinct candidates (PlanResult::kept).
    int keep = 10;
    /// rho of the unit-free lambda_min, m; default: that of epsilon for the grasp given
    /// (unitFreeStiffness), one for the whole plan.
    std::optional<double> characteristicLength;
    /// Checked between candidates; when it reads true the plan stops (cancelled).
    const std::atomic<bool>* cancel = nullptr;
    /// Incremented as candidates are done, for a progress bar.
    std::atomic<int>* done = nullptr;
};

/// One candidate: the object placed at `pose`, the hand closed onto it with the squeeze,
/// balanced and analysed.
struct PlanCandidate {
    int index = 0;        ///< from 0: the grasp's own pose, then the samples of the box, then the local searches
    int search = -1;      ///< the local search it belongs to (-1: a sample of the box)
    Pose2 pose;           ///< the object pose, base frame
    double squeeze = 0.0; ///< N
    Verdict verdict = Verdict::Degenerate;
    double objective = 0.0; ///< NaN where there is none
    double lambdaMin = 0.0; ///< unit-free lambda_1, N/m (NaN without an analysis)
    bool stable = false;
    /// Closed, in equilibrium, layout without error, with a value of the objective.
    bool feasible = false;
    std::string violation; ///< the first thing that is not so, in words (empty when feasible)
    /// The farthest a contact's pad stays from the outline after closing, m (0 when every pad
    /// touches or goes in): the local searches take "pads reach" as a constraint on it.
    double reachGap = 0.0;
};

/// The better of two candidates: feasible over not, then stable over not, then the larger
/// objective; ties keep the lower index.
bool betterCandidate(const PlanCandidate& a, const PlanCandidate& b);

struct PlanResult {
    bool ok = false;   ///< the input was usable and a plan took place
    std::string error; ///< a bad option, naming it and the value
    bool cancelled = false;
    /// The best candidate is feasible and stable: a valid grasp (graspValid) was found.
    bool found = false;
    std::string message; ///< what was found, or why nothing was, in words
    DesignObjective objective = DesignObjective::LambdaMin;
    double characteristicLength = 0.0;     ///< rho, m
    std::vector<PlanCandidate> candidates; ///< every one, by index
    /// Indices into candidates of the feasible ones, best first.
    std::vector<int> ranking;
    /// Indices into candidates of the best `keep` of the ranking that lie apart (by 1 % of the
    /// box along some axis) from the better ones kept: distinct grasps, best first.
    std::vector<int> kept;
    /// Their closed grasps, in the same order.
    std::vector<Grasp> grasps;
};

/// Why planGrasp would refuse these options (naming the option and the value); empty when it
/// would run.
std::string planInputError(const Grasp& grasp, const PlanOptions& options);

/// rho of the plan: the options' or epsilon's for the grasp (NaN when it has none).
double planCharacteristicLength(const Grasp& grasp, const PlanOptions& options);

/// One candidate: the grasp with its object at `pose`, closeHand with the squeeze (balanced),
/// analyze() and the constraints; the closed grasp in `closed` when given. Deterministic: a
/// candidate's numbers depend only on the grasp, the pose, the squeeze and rho.
PlanCandidate evaluatePlanCandidate(const Grasp& grasp, const Pose2& pose, double squeeze, DesignObjective objective,
                                    double rho, Grasp* closed = nullptr);

/// GraspIt!'s planner with H^fs as the judge: samples the box (a shifted Halton sequence, on the
/// worker threads), then runs derivative-free local searches (NLopt COBYLA, one per thread) from
/// the best distinct samples with the rest of the candidates. Ranks the candidates by the
/// objective under the constraints closed, in equilibrium and layout without error.
PlanResult planGrasp(const Grasp& grasp, const PlanOptions& options = {});

} // namespace prehensile
