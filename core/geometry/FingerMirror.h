#pragma once

#include "model/Grasp.h"

namespace prehensile {

/// The mirror image of a finger about the object's y axis through the object frame's origin:
/// the base reflected (its x axis reflected, so that the frame stays right-handed), every
/// revolute joint and offset angle negated, prismatic slides kept, every contact on the other
/// side of its link with its normal tilt negated, and an explicit closing direction negated. The
/// mirrored finger touches the mirrored object as the finger touches the object.
Finger mirroredFinger(const Grasp& grasp, const Finger& finger);

} // namespace prehensile
