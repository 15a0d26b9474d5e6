#pragma once

#include "mechanics/Analysis.h"
#include "mechanics/LargeMotionSolver.h"
#include "mechanics/LoadedEquilibrium.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// loadedEquilibrium for many loads on one grasp: the explicit energy's constant parts
/// (LargeMotionSolver) are prepared once, and each solve may start from a nearby equilibrium,
/// its eps and its fingers' (alpha, beta), as a continuation in the load does.
class LoadedEquilibriumSolver {
public:
    /// `analysis` must be that of `grasp`; problem() says why no load can be solved for (the grasp
    /// is not stable, or the explicit energy cannot follow it).
    LoadedEquilibriumSolver(const Grasp& grasp, const Analysis& analysis, const MinimizeOptions& options = {});

    /// Empty when loads can be solved for; otherwise why not, in words.
    const std::string& problem() const { return problem_; }

    /// The minimum under `applied` (loadedEquilibrium's rules), Newton started from `start` (or the
    /// linear model's H^fs^-1 applied) with the fingers warm-started from `warm` (or their
    /// first-order motion).
    LoadedEquilibrium solve(const Eigen::Vector3d& applied, const Eigen::Vector3d* start = nullptr,
                            const std::vector<FingerDisplacement>* warm = nullptr) const;

    /// H^fs of the unloaded grasp (the reduced Hessian at zero extra load).
    const Eigen::Matrix3d& stiffness() const { return stiffness_; }

private:
    Grasp loadOnly_; ///< the object pose and loads, for their potential (loadDerivatives)
    Eigen::Matrix3d stiffness_ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d loadWrench_ = Eigen::Vector3d::Zero();
    std::optional<LargeMotionSolver> solver_; ///< made only for a stable grasp
    std::string problem_;
    double contactForce_ = 1.0; ///< sum of the normal forces and the grasp's load, N
    double lever_ = 1.0;        ///< m: the gradient's moment unit is the force unit times this
    double energyScale_ = 0.0;  ///< J: the rounding of E is about 1e-16 of it
};

} // namespace prehensile
