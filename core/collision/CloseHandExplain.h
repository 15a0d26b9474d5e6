#pragma once
// Close Hand in words, and the checks keepFingersClosed makes of a state: internal to
// core/collision (CloseHand.cpp), the public names are in CloseHand.h.

#include "collision/CloseHand.h"
#include "geometry/Transform2.h"

#include <string>
#include <vector>

namespace prehensile {

/// The part of a link's box a point on its boundary lies on: an end face (x = 0 or the length)
/// or a long side; `toLink` takes the base frame to the link's joint frame.
LinkPart boxPartAt(const Link& link, const Transform2& toLink, const Eigen::Vector2d& point);

/// ClosedJoint::explanation for a joint of `closed` (the grasp as the hand closed it).
std::string explainStop(const Grasp& closed, const ClosedJoint& joint, const CloseHandOptions& options);

/// The problem of a finger whose joint stopped on a link or a palm: its explanation.
bool stoppedByABody(const ClosedJoint& joint);

/// Every value of a joint's q0 and of a contact's position, surface offset, normal tilt and
/// kappa_o that differs between the two grasps (of one shape: the same fingers, joints and
/// contacts; created or removed contacts are listed by their position).
std::vector<ChangedValue> changedValues(const Grasp& before, const Grasp& after);

} // namespace prehensile
