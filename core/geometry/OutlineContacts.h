#pragma once

#include "geometry/ObjectOutline.h"
#include "model/ContactRef.h"
#include "model/Grasp.h"

#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// The outline point nearest one contact point (the origin of its Lf), with the outline's
/// curvature there: the kappa_o the contact has when it follows the outline.
struct ContactOutlinePoint {
    ContactRef ref;
    OutlinePoint nearest;
};

/// For every contact, in the order of the analysis, the nearest outline point and its curvature.
/// Empty when the grasp has no outline.
std::vector<ContactOutlinePoint> outlineCurvatureAtContacts(const Grasp& grasp);

struct SnapOptions {
    /// Largest distance left between the link surface and the outline that still counts as
    /// touching (a link that only just misses the object cannot touch it by sliding), m.
    double maxResidual = 1e-6;
};

/// Where a contact goes when snapped to the outline.
struct SnapResult {
    std::optional<Contact> contact; ///< the placed contact; empty when no placement touches
    OutlinePoint touch;             ///< the outline point it touches
    double residual = 0.0;          ///< distance left between link surface and outline, m
    std::string message;            ///< why there is no placement, naming the contact
};

/// Places a contact so that its link surface touches the outline with the link normal opposite
/// the outline normal, keeping the joints, the object and the contact's side, kappa_f and forces.
///
/// The link surface at a contact is a circle of radius 1/kappa_f (a straight line for kappa_f = 0)
/// whose centre stays at its distance from the link axis; the contact slides along the link
/// (position) and round that circle (normal tilt, which for a curved surface also changes the
/// surface offset). It touches the outline at q where the surface centre is q + n_o(q) / kappa_f,
/// so the placements are the outline points whose such centre lies on the line the centre slides
/// on. Among them the one with the contact on its link, the normal on the contact's side, and
/// nearest the contact's current position wins. A link tangent to the object keeps tilt 0; a flat
/// surface that cuts the outline gets the tilt of the outline normal where it cuts. kappa_o is
/// set from the outline when the contact follows it.
SnapResult snapContactToOutline(const Grasp& grasp, const ContactRef& ref, const SnapOptions& options = {});

} // namespace prehensile
