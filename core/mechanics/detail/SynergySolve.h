#pragma once

// Internal to core/mechanics: the coupled solve of a hand with synergies (SynergySolve.cpp), which
// analyzeInto calls after the per-finger solves. Not part of the API.

#include "geometry/Transform2.h"
#include "mechanics/Analysis.h"
#include "mechanics/ContactJacobian.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace prehensile::detail {

/// What the coupled solve found (docs/analysis.md, "Synergies").
struct SynergyCoupling {
    bool solved = false;
    std::string why;       ///< when not solved: in words, naming the field
    int negativeModes = 0; ///< negative eigenvalues of the synergies' condensed block A_zz
    /// H^fs's change from the sum of the fingers' H_i: -A_ez A_zz^-1 A_ze (zero without flexible synergies)
    Eigen::Matrix3d correction = Eigen::Matrix3d::Zero();
    /// d dz / d eps: the synergy coordinates following the object (one row per synergy; a rigid
    /// synergy's row is zero)
    Eigen::MatrixXd rates;
    /// Per finger, the coupled Q_i (3 x m_i): the finger's w following eps with the synergies free.
    std::vector<Eigen::MatrixXd> q;
    /// Per finger, the beta columns' spring directions: Q_i's beta columns minus (S_i rates)^T, the
    /// first-order deformation of each joint spring (beta - S_i dz) per eps.
    std::vector<Eigen::MatrixXd> springDirections;
    double solveRoundoff = 0.0; ///< rounding of the correction, as FingerResult::solveRoundoff
    double termSize = 0.0;
};

/// The synergies' columns of S for finger `finger` (n_i x count), rows in the finger's joint order.
Eigen::MatrixXd synergyRows(const Grasp& grasp, int finger);

/// Condenses every finger's w with the synergy coordinates dz beside them: per finger
/// A_i = [U_ee 0; 0 S_i^T K_q S_i] - [U_we B_z]^T U_ww^-1 [U_we B_z] with B_z = [0; -K_q S_i] over
/// the free coordinates, summed with diag(0, K_z), then H^fs = sum H_i - A_ez A_zz^-1 A_ze. Rigid
/// synergies are held (their columns drop out). Expects a valid grasp whose fingers' U_ww are not
/// singular (the per-finger solves checked it); jacobians: each finger's, in the drawn pose.
SynergyCoupling synergyCoupling(const Grasp& grasp, const std::vector<FingerJacobians>& jacobians);

/// Whether the hand has a synergy that is not rigid: its fingers are then coupled. Rigid synergies
/// alone hold every joint reference, and the fingers stay independent (SynGrasp's K_z^-1 = 0).
bool hasFlexibleSynergies(const Grasp& grasp);

/// The hook of analyzeInto after the per-finger solves (a hand with flexible synergies): H^fs gets
/// the coupled correction, each finger's Q_i and force rates follow the synergies, and the
/// sensitivities are taken with the coupled Q_i (each joint spring deforming by beta - S_i dz),
/// with dH/dk_z = r_k r_k^T (r_k: d dz_k / d eps) beside them. negativeModes: A_zz's negative
/// eigenvalues. false, with a.reason and a problem, when the coupled system has no solution.
bool coupleSynergies(const Grasp& grasp, const Transform2& objectPose, bool withSensitivities, Analysis& a,
                     double& solveRoundoff, double& termSize, int& negativeModes);

} // namespace prehensile::detail
