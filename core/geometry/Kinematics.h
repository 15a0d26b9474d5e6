#pragma once

#include "geometry/Transform2.h"
#include "model/Grasp.h"

#include <vector>

namespace prehensile {

/// Frames of one finger in the grasp base frame, in the drawn configuration (all q = q0).
struct FingerFrames {
    Transform2 base;                                   ///< ^bA_i0
    std::vector<Transform2> joints;                    ///< ^bA_ij: frame of joint j after its motion q0
    std::vector<Transform2> baseContacts;              ///< ^bA_Lf of each base (palm) contact
    std::vector<std::vector<Transform2>> linkContacts; ///< [joint][contact] ^bA_Lfij
};

/// Frame of a contact surface (Lf) in the frame of the link that carries it.
Transform2 contactFrameOnLink(const Contact& contact);

/// The joint frame of a joint placed at `parentFrameEnd` (the end of the previous link, or the
/// finger base), with joint value q.
Transform2 jointFrame(const Transform2& parentFrameEnd, const Joint& joint, double q);

/// Forward kinematics of a finger with joint values q0 + delta (delta may be empty: all zero).
FingerFrames fingerFrames(const Finger& finger, const double* delta = nullptr);

/// Object contact frame Lo of a finger contact frame Lf: Lf rotated by pi, eq. (16).
Transform2 objectContactFrame(const Transform2& fingerContactFrame);

} // namespace prehensile
