#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace prehensile {

/// Which side of the link axis a contact's surface lies on, seen looking along the link.
enum class Side { Left, Right };

/// How the two surfaces may move against each other at a contact (docs/analysis.md, "Contact
/// models"). alpha_o and alpha_f are the arc lengths the contact point moves along the object and
/// the link surface (eqs. (14)-(15)), each in its own contact frame, whose y axes are opposite.
enum class ContactModel {
    Sliding, ///< the paper's: alpha_o and alpha_f are free (frictionless sliding)
    Rolling, ///< no slip: the contact point moves equally along both surfaces, alpha_o = -alpha_f
    Sticking ///< no relative motion along the surfaces: alpha_o = alpha_f = 0
};

/// "sliding", "rolling", "sticking": the words of the project file.
inline const char* contactModelName(ContactModel m)
{
    switch (m) {
    case ContactModel::Rolling:
        return "rolling";
    case ContactModel::Sticking:
        return "sticking";
    case ContactModel::Sliding:
        break;
    }
    return "sliding";
}

/// Where a contact lies. Pinned: its geometry (position, side, surface offset, normal tilt,
/// kappa_f) and material are stored as typed. Otherwise it lies on an element of its link's
/// surface (model/LinkProfile.h) at the arc parameter Contact::arc, and its geometry and material
/// are derived from that element (geometry/ContactGeometry.h, deriveContactGeometry).
enum class ContactPlace {
    Pinned,  ///< typed by hand, stored as is (a base contact is always pinned)
    BoxFace, ///< on the long face of the link's box on Contact::side; arc: m from the joint end
    Segment  ///< on profile segment Contact::segment of its link; arc: m from its midpoint
};

/// "pinned", "face", "segment": the words of the project file.
inline const char* contactPlaceName(ContactPlace p)
{
    switch (p) {
    case ContactPlace::BoxFace:
        return "face";
    case ContactPlace::Segment:
        return "segment";
    case ContactPlace::Pinned:
        break;
    }
    return "pinned";
}

/// One contact between a link surface and the object (SI units).
///
/// The finger contact frame Lf sits on the link surface: its x axis is the outward normal of
/// the link surface (pointing at the object). In the link (joint) frame its origin is at
/// (position, +-surfaceOffset) and its x axis points at angle +-pi/2 + normalTilt. The object
/// contact frame is Lf rotated by pi, eq. (16), so it is not stored.
struct Contact {
    double position = 0.0;      ///< distance along the link axis from the joint, m
    Side side = Side::Left;     ///< side of the link axis the surface is on
    double surfaceOffset = 0.0; ///< distance of the contact point from the link axis, m
    double normalTilt = 0.0;    ///< tilt of the normal from perpendicular to the link, rad
    double kappaFinger = 0.0;   ///< kappa_f: curvature of the link surface, 1/m (>0 convex)
    double kappaObject = 0.0;   ///< kappa_o: curvature of the object surface, 1/m (>0 convex)
    /// S_p: stiffness of the link surface in Lf, for (x, y, zeta): N/m, N/m, Nm/rad and
    /// N/rad off the diagonal. Symmetric positive definite over the axes that are not rigid.
    Eigen::Matrix3d surfaceStiffness = Eigen::Matrix3d::Identity();
    /// The axes of S_p (x, y, zeta) along which the surface is exactly rigid: it does not deform
    /// (q_r = 0, a constraint whose force the equilibrium decides: docs/analysis.md, "Rigid
    /// surfaces"). A rigid axis has no stiffness: its row and column of surfaceStiffness are unused
    /// and must be 0 off the diagonal (the reader stores 0 on it).
    std::array<bool, 3> rigid{false, false, false};
    bool anyRigid() const { return rigid[0] || rigid[1] || rigid[2]; }
    double normalForce = 0.0; ///< magnitude of the normal force, N (> 0: the link presses)
    /// kappa_o follows the object outline: editors set kappaObject to the outline's curvature at
    /// the outline point nearest the contact (outlineCurvatureAtContacts) whenever things move.
    bool kappaObjectFromOutline = false;
    /// mu: the Coulomb friction coefficient of the pair of surfaces (>= 0; 0: frictionless). The
    /// stiffness analysis is the paper's sliding model whatever it is; the grasp's force closure
    /// and quality (GraspQuality.h) use it: the contact can push anywhere in its friction cone.
    double friction = 0.0;
    ContactModel model = ContactModel::Sliding;
    /// f_t: the tangential (friction) force the link applies to the object, N, along the y axis of
    /// Lf (as normalForce is the one it applies along the normal; the surface force is
    /// tau_p = (-normalForce, -f_t, 0)). A sliding contact carries none; a rolling or sticking one
    /// may, up to friction * normalForce.
    double tangentialForce = 0.0;
    /// Where it lies: pinned (the default), on a box face or on a profile segment.
    ContactPlace on = ContactPlace::Pinned;
    int segment = 0;  ///< index into Link::profile when on == Segment
    double arc = 0.0; ///< s, m: along the face from the joint end, or along the segment from its midpoint
    bool pinned() const { return on == ContactPlace::Pinned; }

    friend bool operator==(const Contact& a, const Contact& b)
    {
        return a.position == b.position && a.side == b.side && a.surfaceOffset == b.surfaceOffset &&
               a.normalTilt == b.normalTilt && a.kappaFinger == b.kappaFinger && a.kappaObject == b.kappaObject &&
               a.surfaceStiffness == b.surfaceStiffness && a.normalForce == b.normalForce &&
               a.kappaObjectFromOutline == b.kappaObjectFromOutline && a.friction == b.friction && a.model == b.model &&
               a.tangentialForce == b.tangentialForce && a.rigid == b.rigid && a.on == b.on && a.segment == b.segment &&
               a.arc == b.arc;
    }
};

/// S_p over the axes that deform: the row and column of each rigid axis replaced by those of the
/// identity times the largest diagonal entry of the others (1 when every axis is rigid), so that it
/// is positive definite exactly when the stiffness of the deforming axes is.
inline Eigen::Matrix3d deformingStiffness(const Contact& c)
{
    Eigen::Matrix3d s = c.surfaceStiffness;
    double big = 0.0;
    for (int a = 0; a < 3; ++a) {
        if (!c.rigid[static_cast<std::size_t>(a)]) {
            big = std::max(big, std::abs(s(a, a)));
        }
    }
    for (int a = 0; a < 3; ++a) {
        if (c.rigid[static_cast<std::size_t>(a)]) {
            s.row(a).setZero();
            s.col(a).setZero();
            s(a, a) = big > 0.0 ? big : 1.0;
        }
    }
    return s;
}

} // namespace prehensile
