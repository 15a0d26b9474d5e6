#pragma once

#include "model/Finger.h"
#include "model/ObjectShape.h"
#include "model/Pose2.h"

#include <cstddef>
#include <string>
#include <vector>

namespace prehensile {

/// A planar enveloping grasp: the object reference frame (the frame eps_o and H^fs are
/// expressed in, eq. (13)) and the fingers, all in the base frame of the hand. SI units.
struct Grasp {
    std::string name;
    std::string description;
    Pose2 objectPose;
    ObjectShape objectShape;
    std::vector<Finger> fingers;

    friend bool operator==(const Grasp&, const Grasp&) = default;
};

/// Limits the model and its file format accept.
struct GraspLimits {
    static constexpr int maxFingers = 16;
    static constexpr int maxJoints = 10;
    static constexpr int maxContactsPerLink = 8;
    /// Longest name (of the grasp or of a finger) and description, in bytes of UTF-8.
    static constexpr std::size_t maxNameBytes = 256;
    static constexpr std::size_t maxDescriptionBytes = 64 * 1024;
    /// Most vertices a rounded-polygon outline may have.
    static constexpr std::size_t maxOutlineVertices = 256;
};

} // namespace prehensile
