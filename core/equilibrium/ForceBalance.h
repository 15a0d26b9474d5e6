#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// Bounds on one contact's balanced normal force, N (the optimiser's bounds of a force it sets;
/// lower == upper holds it fixed).
struct ForceBound {
    ContactRef contact;
    double lower = 0.0;
    double upper = 0.0;
};

struct BalanceOptions {
    double minimumForce = 0.1; ///< every balanced normal force is at least this, N (> 0)
    /// These contacts' forces also lie within their bounds (and above the minimum).
    std::vector<ForceBound> forceBounds;
};

/// The result of balanceForces. Pre-torques are not part of it: the analysis derives them from
/// the forces by eq. (27).
struct ForceBalance {
    bool balanced = false;
    std::vector<ContactRef> contacts;                   ///< in the order of the analysis
    Eigen::VectorXd forces;                             ///< balanced normal forces, N (when balanced)
    Eigen::Vector3d residual = Eigen::Vector3d::Zero(); ///< G^fs of the balanced forces
    std::optional<Grasp> grasp;                         ///< the grasp with the balanced forces
    std::string error;                                  ///< why there is no balance (when not balanced)
    /// When not balanced: an object motion (x, y, zeta; object frame) towards which every contact
    /// pushes or is neutral and none resists (the Farkas certificate), zero when not found.
    Eigen::Vector3d unbalancedMotion = Eigen::Vector3d::Zero();
};

/// "Balance forces": the normal forces f closest to the grasp's forces f0 in the relative least
/// squares sense, min sum_c ((f_c - f0_c) / f0_c)^2, with G^fs = W f = 0 and every f_c >= the
/// minimum. With f = N z over an orthonormal basis N of the null space of W the equilibrium is
/// exact; the rest is a least squares problem with inequalities, solved as Lawson and Hanson's
/// LSI -> LDP -> NNLS (see LeastDistance.h). When no solution exists `error` says why: all
/// contact normals in one half-plane, or the moment cannot be balanced (with the point the
/// contacts turn the object about). With loads (Grasp::load) the forces carry them: W f equals
/// the loads' wrench, with f = f_p + N z over a least-norm particular solution f_p; when no
/// pressing forces can carry the load `error` says so. Bounds on some forces
/// (BalanceOptions::forceBounds) are further inequalities of the same problem.
ForceBalance balanceForces(const Grasp& grasp, const BalanceOptions& options = {});

/// The internal-force (squeezing) space of the contacts: forces with W f = 0.
struct InternalForces {
    int contactCount = 0;
    int rank = 0;               ///< of the 3 x n contact wrench matrix W
    int nullSpaceDimension = 0; ///< n - rank: internal forces of either sign
    /// Dimension of the internal forces the contacts can really exert (f >= 0, W f = 0: the
    /// linear span of that cone). Equals nullSpaceDimension when some internal force presses at
    /// every contact; 0 when no contact can press in equilibrium.
    int dimension = 0;
    std::vector<bool> canPress; ///< contact c carries force in some internal force f >= 0
};

InternalForces internalForces(const Grasp& grasp);

/// The columns c of a 3 x n wrench matrix W for which some f >= 0 with W f = 0 has f_c > 0 (the
/// contacts that can press in equilibrium), ascending. Linear in n (see the .cpp).
std::vector<Eigen::Index> pressingContacts(const Eigen::MatrixXd& wrenches);

/// The grasp with its internal force scaled: f = f_r + f_n with f_n the projection of the forces
/// on the null space of W becomes f_r + factor f_n, so G^fs is unchanged (for a balanced grasp
/// all forces scale by factor). Fails (message) for factor <= 0 or when a force would not press.
struct ScaledForces {
    std::optional<Grasp> grasp;
    std::string message;
};

ScaledForces scaleInternalForce(const Grasp& grasp, double factor);

} // namespace prehensile
