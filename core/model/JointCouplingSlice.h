#pragma once

// A joint's share of its finger's coupling (version 8): what inserting or removing a joint takes
// out of, or puts into, joint_stiffness and the tendons' radii.

#include "model/Finger.h"

#include <cstddef>
#include <vector>

namespace prehensile {

/// One joint's share of its finger's coupling: its row of joint_stiffness (empty when the finger has
/// none) and its radius on each tendon.
struct JointCouplingSlice {
    std::vector<double> row;
    std::vector<double> radii;
};

/// After joint `index` is inserted into the finger: joint_stiffness gets its row and column (from
/// `slice`, zeros without one; none when the finger has no joint_stiffness) and each tendon its
/// radius (the slice's, else 0), so the shapes follow the joints.
void insertJointCoupling(Finger& finger, std::size_t index, const JointCouplingSlice& slice = {});

/// Before joint `index` is removed: takes its row and column out of joint_stiffness and its radius
/// out of each tendon, and returns them (insertJointCoupling puts them back).
JointCouplingSlice removeJointCoupling(Finger& finger, std::size_t index);

} // namespace prehensile
