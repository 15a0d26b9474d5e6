#pragma once

#include "model/Joint.h"
#include "model/Pose2.h"

#include <string>
#include <vector>

namespace prehensile {

/// A tendon routed over a pulley at each joint of its finger (file key `tendons`, version 8). Its
/// length changes by sum r_j beta_j, so it adds k_t r r^T to the finger's joint stiffness; its
/// tension t applies the joint torques r t.
struct Tendon {
    /// One moment arm per joint of the finger, m (a transmission ratio for a prismatic joint); the
    /// sign is the routing side, positive flexes the joint in its closing direction.
    std::vector<double> radii;
    double stiffness = 0.0; ///< k_t, N/m, >= 0; 0: a force-controlled motor that holds the tension
    double tension = 0.0;   ///< t, N, >= 0 (a tendon pulls)

    friend bool operator==(const Tendon&, const Tendon&) = default;
};

/// A serial finger: a base pose in the grasp base frame and a chain of joints.
/// baseContacts sit on the fixed base (the palm): a finger with no joints is a palm contact set.
struct Finger {
    std::string name;
    Pose2 base;
    std::vector<Contact> baseContacts;
    std::vector<Joint> joints;
    /// Coupled joint stiffness K_c (file key `joint_stiffness`, version 8): n x n symmetric rows
    /// (n the joints, SI units per joint kind), added to the joints' own s_a and to the tendons'
    /// k_t r r^T; empty: none. The sum must be positive semidefinite (model/JointCoupling.h).
    std::vector<std::vector<double>> jointStiffness;
    std::vector<Tendon> tendons;

    friend bool operator==(const Finger&, const Finger&) = default;
};

} // namespace prehensile
