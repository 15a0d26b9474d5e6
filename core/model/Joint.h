#pragma once

#include "model/Contact.h"
#include "model/LinkProfile.h"

#include <limits>
#include <optional>
#include <vector>

namespace prehensile {

enum class JointType { Revolute, Prismatic };

/// The link a joint drives: from the joint along the x axis of the joint frame.
struct Link {
    double length = 0.0;    ///< m; the next joint sits at the end of the link
    double thickness = 0.0; ///< m; drawing and layout checks only
    std::vector<Contact> contacts;
    /// Profile segments (pads) on its surface besides the box's two long faces, at most
    /// GraspLimits::maxSegmentsPerLink.
    std::vector<ProfileSegment> profile;
    /// The material of the box faces and of the segments without their own.
    SurfaceMaterial surface;

    friend bool operator==(const Link&, const Link&) = default;
};

/// One joint and the link it drives.
///
/// The joint frame is placed at the end of the previous link (or at the finger base), turned by
/// offsetAngle. A revolute joint then turns by q (rad); a prismatic joint slides by q (m) along
/// the x axis of its frame, eq. (2). initialValue is q in the drawn (loaded) configuration.
struct Joint {
    JointType type = JointType::Revolute;
    double offsetAngle = 0.0;  ///< rad
    double initialValue = 0.0; ///< q0: rad (revolute) or m (prismatic)
    double stiffness = 1.0;    ///< s_a: Nm/rad (revolute) or N/m (prismatic), > 0
    /// The sense of q that closes the hand (+1 or -1); 0: the default, towards the side the
    /// contacts of this link and the links after it face (closingDirection in CloseHand.h).
    int closingDirection = 0;
    /// Joint limits q_min < q_max, in the units of q0 and measured like it (file keys q_min and
    /// q_max, version 7); -infinity and +infinity: no limit, and then the key is not written.
    /// Close Hand stops a joint at its limit; a q0 outside them is a layout error.
    double minValue = -std::numeric_limits<double>::infinity();
    double maxValue = std::numeric_limits<double>::infinity();
    /// The free value of the joint's return spring (file key rest_angle, version 8), in the units
    /// of q0 and measured like it; none: the spring's pre-torque follows the typed contact forces
    /// (eq. (27)). A finger whose joints all have one and whose tendon pulls gets its contact
    /// forces from the actuation (mechanics/Actuation.h).
    std::optional<double> restAngle;
    Link link;

    bool hasMinValue() const { return minValue > -std::numeric_limits<double>::infinity(); }
    bool hasMaxValue() const { return maxValue < std::numeric_limits<double>::infinity(); }

    friend bool operator==(const Joint&, const Joint&) = default;
};

} // namespace prehensile
