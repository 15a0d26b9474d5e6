#pragma once

// A finger's joint stiffness beyond its joints' own springs: the coupled joint_stiffness and the
// tendons' k_t r r^T (version 8). One home for the sum, the rule it must satisfy and its words.

#include "model/Finger.h"
#include "model/Validation.h"

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

namespace prehensile {

struct Grasp;

/// Whether the finger's joints are coupled: a joint_stiffness, or a tendon of stiffness > 0. A
/// finger without coupling keeps the diagonal diag(s_a) and its fast solve.
bool hasJointCoupling(const Finger& finger);

/// Calls add(a, b, value) for the coupling's entries, every (a, b) of both triangles, summed
/// over joint_stiffness and the tendons (an (a, b) may come more than once). Allocates nothing:
/// the solves call it on every drag event. Expects the shapes validateJointCoupling checks.
template <class Add> void forEachJointCoupling(const Finger& finger, const Add& add)
{
    const std::size_t n = finger.joints.size();
    if (finger.jointStiffness.size() == n) {
        for (std::size_t a = 0; a < n; ++a) {
            for (std::size_t b = 0; b < n && finger.jointStiffness[a].size() == n; ++b) {
                if (finger.jointStiffness[a][b] != 0.0) {
                    add(static_cast<int>(a), static_cast<int>(b), finger.jointStiffness[a][b]);
                }
            }
        }
    }
    for (const Tendon& t : finger.tendons) {
        if (t.stiffness == 0.0 || t.radii.size() != n) {
            continue;
        }
        for (std::size_t a = 0; a < n; ++a) {
            for (std::size_t b = 0; b < n; ++b) {
                // k_t r r^T, the product taken in one order for (a, b) and (b, a): symmetric to the bit
                const std::size_t lo = std::min(a, b);
                const std::size_t hi = std::max(a, b);
                add(static_cast<int>(a), static_cast<int>(b), t.stiffness * t.radii[lo] * t.radii[hi]);
            }
        }
    }
}

/// Whether the finger's contact forces come from its actuation (version 8): it has joints, each
/// with a rest_angle, and a tendon that pulls (tension > 0). Its contacts then carry no typed
/// normal_force; mechanics/Actuation.h computes them.
bool forcesFromActuation(const Finger& finger);

/// The normal force an actuated finger's contacts hold in the model: a placeholder, since the
/// file has none (the reader sets it) and the analysis computes the real ones.
inline constexpr double actuatedForcePlaceholder = 1.0;

/// Puts the placeholder back in every contact of every actuated finger, so that a grasp whose
/// forces a tool rescaled or balanced writes and reads back as it is (its computed forces are
/// never stored). True when anything changed.
bool holdActuatedPlaceholders(Grasp& grasp);

/// K_c + sum_t k_t r_t r_t^T (n x n, n the finger's joints): the finger's joint stiffness beyond
/// its joints' own diag(s_a). Zero without coupling. Expects the shapes validateJointCoupling checks.
Eigen::MatrixXd jointCoupling(const Finger& finger);

/// diag(s_a) + jointCoupling(finger): the whole joint stiffness K_q of the finger.
Eigen::MatrixXd jointStiffnessMatrix(const Finger& finger);

/// The problems of the finger's joint_stiffness and tendons: n rows of n finite numbers, symmetric;
/// one finite radius per joint, a stiffness >= 0 and a tension >= 0 per tendon; and the whole K_q
/// positive semidefinite (else the message names the eigenvalue and the joint direction that gives
/// way). Empty when the finger has neither key or both are fine.
std::vector<GraspProblem> validateJointCoupling(const Finger& finger, int fingerIndex);

} // namespace prehensile
