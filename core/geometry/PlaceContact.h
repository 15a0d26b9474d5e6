#pragma once

#include "geometry/LinkSurface.h"
#include "model/ContactRef.h"
#include "model/Grasp.h"

#include <optional>
#include <string>

namespace prehensile {

struct PlaceContactOptions {
    /// Farthest the pad may be from the outline, either way, and still count as touching it, m
    /// (the layout checks' gap tolerance: a placed contact is layout-clean).
    double maxGap = 1e-4;
    /// Largest angle between the pad's normal and the opposite of the outline's where they
    /// touch, rad: more, and the pad touches with its edge, not tangent.
    double maxNormalMismatch = 1e-6;
};

/// A contact placed on the outline by geometry.
struct ContactOnOutline {
    std::optional<Contact> contact; ///< the placed contact; empty when the pad does not touch
    SurfaceGap touch;               ///< where the pad comes nearest the object, base frame
    std::string message;            ///< why it was not placed, naming the contact and the distance
};

/// The pad a contact describes on its link (or, for a base contact, on the finger base: a pad as
/// wide as its surface offset), in the base frame of the grasp in its drawn posture.
PadSurface placedPad(const Grasp& grasp, const ContactRef& ref);

/// Places a contact where its pad touches the object outline, for the fingers as they stand: the
/// pad's surface is fixed on its link, and the contact moves along it to the point nearest the
/// outline (where, if the pad touches, the two surfaces are tangent). Position, surface_offset and
/// normal_tilt are set so that the contact point lies on the pad with its normal opposite the
/// outline's, and kappa_o to the outline's curvature there; side, kappa_f, the stiffness and the
/// force are kept. A pad that stays farther than maxGap from the outline, or goes deeper than
/// that into the object, or that touches with the edge of its pad (not tangent), is reported and
/// nothing is placed.
ContactOnOutline placeContactOnOutline(const Grasp& grasp, const ContactRef& ref,
                                       const PlaceContactOptions& options = {});

} // namespace prehensile
