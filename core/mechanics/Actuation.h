#pragma once

// Forces from actuation (version 8, docs/analysis.md, "Actuation"): a finger whose joints all have
// a rest_angle and whose tendon pulls gets its contact normal forces from the joint balance
// J^T f = r t - K_q (q - q_rest), not from the file.

#include "model/Grasp.h"
#include "model/Validation.h"

#include <Eigen/Core>
#include <optional>

namespace prehensile {

/// The torques (forces, for a prismatic joint) that the finger's contacts must balance at its drawn
/// posture: K_q (q0 - q_rest) - sum_t t_t r_t, with K_q = diag(s_a) + the coupling
/// (model/JointCoupling.h). They are the joint torques tau_a of eq. (27): the finger is in balance
/// when its contact forces give exactly these. Expects forcesFromActuation(finger).
Eigen::VectorXd actuationTorques(const Finger& finger);

struct ActuatedForces {
    /// The grasp with the computed normal forces in place of the placeholders of the actuated
    /// fingers (every other value as given); the input grasp where no finger is actuated.
    Grasp grasp;
    /// A finger joint that the contacts cannot balance (too few contacts, or none where the torque
    /// acts), or a contact whose computed normal force is not positive (it opens: ejection), in
    /// words; nullopt when every actuated finger is balanced with every contact pressing.
    std::optional<GraspProblem> problem;
};

/// The normal forces of every actuated finger's sliding contacts (a rolling or sticking contact
/// keeps its typed tangential force). Per finger: exact when its contacts set its joints' torques
/// (as many independent contacts as joints); when some finger has more, all actuated fingers'
/// balances are solved together with the object's equilibrium G^fs = 0, the least-norm forces
/// that satisfy both; when too few, the least-squares forces, and the joint left with the largest
/// unbalanced torque is named.
ActuatedForces actuatedForces(const Grasp& grasp);

/// Whether any finger of the grasp is actuated (forcesFromActuation).
bool anyForcesFromActuation(const Grasp& grasp);

/// The contact forces the grasp actually has, typed or computed: `grasp` itself when no finger is
/// actuated (no copy), otherwise `computed` set to actuatedForces(grasp).grasp and returned (the
/// least-squares forces when the actuation cannot balance a joint, which analyze() reports). Every
/// tool that reads normal forces (balance, load margins, large motions, export, the editor) reads
/// them through this.
const Grasp& graspWithActualForces(const Grasp& grasp, std::optional<Grasp>& computed);

} // namespace prehensile
