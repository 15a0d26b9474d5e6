#pragma once
// A link's surface: the two long faces of its box and, optionally, profile segments (pads) on
// either side. A contact may lie on one of these elements (Contact::on), its geometry then
// derived from the element in one place (geometry/ContactGeometry.h).

#include "model/Contact.h"

#include <Eigen/Core>
#include <array>
#include <optional>

namespace prehensile {

/// The material of a link surface: what a contact lying on it takes (the defaults are Contact's).
struct SurfaceMaterial {
    /// S_p in the contact frame Lf, for (x, y, zeta), as Contact::surfaceStiffness.
    Eigen::Matrix3d surfaceStiffness = Eigen::Matrix3d::Identity();
    std::array<bool, 3> rigid{false, false, false}; ///< as Contact::rigid
    double friction = 0.0;                          ///< mu, as Contact::friction
    ContactModel model = ContactModel::Sliding;     ///< as Contact::model

    friend bool operator==(const SurfaceMaterial& a, const SurfaceMaterial& b)
    {
        return a.surfaceStiffness == b.surfaceStiffness && a.rigid == b.rigid && a.friction == b.friction &&
               a.model == b.model;
    }
};

/// One profile segment of a link: a circular arc (kappaFinger > 0 convex, < 0 a cup) or a flat
/// piece (0). Its midpoint and the normal there are given exactly as a contact's pad is: in the
/// link's joint frame at (position, +-surfaceOffset) with the outward normal at +-pi/2 +
/// normalTilt (Kinematics.h, contactFrameOnLink). It runs the arc length halfLength to each side
/// of its midpoint (> 0, at most a quarter turn, as PadSurface), and its body fills the room down
/// to the root line at depth surfaceOffset behind the midpoint (PadSurface).
struct ProfileSegment {
    Side side = Side::Left;
    double position = 0.0;      ///< m along the link axis from the joint, of the midpoint
    double surfaceOffset = 0.0; ///< m from the link axis, of the midpoint
    double normalTilt = 0.0;    ///< rad, of the normal at the midpoint
    double kappaFinger = 0.0;   ///< kappa_f, 1/m
    double halfLength = 0.0;    ///< arc length on each side of the midpoint, m
    /// Its own material; none: the link's surface material (Link::surface).
    std::optional<SurfaceMaterial> material;

    friend bool operator==(const ProfileSegment& a, const ProfileSegment& b)
    {
        return a.side == b.side && a.position == b.position && a.surfaceOffset == b.surfaceOffset &&
               a.normalTilt == b.normalTilt && a.kappaFinger == b.kappaFinger && a.halfLength == b.halfLength &&
               a.material == b.material;
    }
};

} // namespace prehensile
