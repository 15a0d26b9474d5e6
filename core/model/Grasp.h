#pragma once

#include "model/Finger.h"
#include "model/ObjectShape.h"
#include "model/Palm.h"
#include "model/Pose2.h"
#include "model/Synergies.h"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// Standard gravity, m/s^2: the default gravity is (0, -standardGravity) in the base frame.
inline constexpr double standardGravity = 9.81;

/// The loads on the object besides the contacts (docs/analysis.md, "Loads"): its weight and a
/// constant external wrench. Both are dead loads (fixed in space as the object moves), so they
/// have a potential: V = -mass gravity . p_com(eps) - external . (x, y, zeta).
struct ObjectLoad {
    double mass = 0.0;                                      ///< kg (>= 0; 0: no weight)
    Eigen::Vector2d centreOfMass = Eigen::Vector2d::Zero(); ///< object frame, m
    Eigen::Vector2d gravity{0.0, -standardGravity};         ///< base frame, m/s^2
    /// (F_x, F_y, M) in N, N, Nm, applied at the object frame's origin; the force's direction is
    /// that of the object frame's axes in the drawn pose, and stays fixed in space.
    Eigen::Vector3d externalWrench = Eigen::Vector3d::Zero();

    /// Whether any load acts (a mass with gravity, or an external wrench).
    bool any() const
    {
        return (mass != 0.0 && gravity != Eigen::Vector2d::Zero()) || externalWrench != Eigen::Vector3d::Zero();
    }

    friend bool operator==(const ObjectLoad& a, const ObjectLoad& b)
    {
        return a.mass == b.mass && a.centreOfMass == b.centreOfMass && a.gravity == b.gravity &&
               a.externalWrench == b.externalWrench;
    }
};

/// A planar enveloping grasp: the object reference frame (the frame eps_o and H^fs are
/// expressed in, eq. (13)) and the fingers, all in the base frame of the hand. SI units.
struct Grasp {
    std::string name;
    std::string description;
    Pose2 objectPose;
    ObjectShape objectShape;
    ObjectLoad load;
    std::vector<Finger> fingers;
    /// The plate the fingers mount on (file format version 7); none: the editor draws a plate
    /// joining the bases, and the layout checks put a disc at each base.
    std::optional<Palm> palm;
    /// The hand's synergies (file format version 9, model/Synergies.h); none: independent fingers.
    Synergies synergies;

    friend bool operator==(const Grasp&, const Grasp&) = default;
};

/// Limits the model and its file format accept.
struct GraspLimits {
    static constexpr int maxFingers = 16;
    static constexpr int maxJoints = 10;
    static constexpr int maxContactsPerLink = 8;
    static constexpr int maxSegmentsPerLink = 8;
    static constexpr int maxTendonsPerFinger = 8;
    /// Longest name (of the grasp or of a finger) and description, in bytes of UTF-8.
    static constexpr std::size_t maxNameBytes = 256;
    static constexpr std::size_t maxDescriptionBytes = 64 * 1024;
    /// Most vertices a rounded-polygon outline may have.
    static constexpr std::size_t maxOutlineVertices = 256;
    /// Most segments a path outline may have (an imported drawing's curve).
    static constexpr std::size_t maxPathSegments = 4096;
};

} // namespace prehensile
