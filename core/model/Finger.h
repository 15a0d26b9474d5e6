#pragma once

#include "model/Joint.h"
#include "model/Pose2.h"

#include <string>
#include <vector>

namespace prehensile {

/// A serial finger: a base pose in the grasp base frame and a chain of joints.
/// baseContacts sit on the fixed base (the palm): a finger with no joints is a palm contact set.
struct Finger {
    std::string name;
    Pose2 base;
    std::vector<Contact> baseContacts;
    std::vector<Joint> joints;

    friend bool operator==(const Finger&, const Finger&) = default;
};

} // namespace prehensile
