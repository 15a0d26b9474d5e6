#pragma once

// Contacts where a closed link touches the outline: made, broken, placed and balanced.
// Used by collision/CloseHand.cpp.

#include "collision/CloseHand.h"
#include "collision/CollisionBodies.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "model/Grasp.h"

#include <optional>

namespace prehensile::detail {

/// The sum of the grasp's normal forces, N, and (count) how many contacts it has.
double totalForce(const Grasp& grasp, int& count);

/// The surface a created contact takes: that of the grasp's first contact (its stiffness and rigid
/// axes), else the paper's.
void copySurface(const Grasp& grasp, Contact& c);

/// Where a profile element of a link touches the outline: its gap, when within the touch tolerance
/// and tangent there (the element's normal opposite the outline's: not its edge), in the base frame.
std::optional<SurfaceGap> elementTouch(const PadSurface& local, const Transform2& frame, const ObjectOutline& outline,
                                       double tolerance);

/// Contacts are what the profile does (docs/analysis.md, "Where a contact lies"): a contact on an
/// element of the link that no longer touches the outline is removed, and each element that
/// touches with no contact on it gets one where it touches, on the element, with its material and
/// a kappa_o that follows the outline. Segments come before the box faces they stand on, and a
/// touch within the link's thickness of a contact already there is that contact's. Pinned contacts
/// are left as they are.
void makeAndBreakContacts(const Grasp& input, Link& link, const Transform2& frame, const ObjectOutline& outline,
                          double tolerance, double normalForce, CloseHandResult& result);

/// Every contact on the outline where its pad touches, then the forces balanced and scaled to the
/// squeeze (the options', else `total` of the grasp's `contactCount` contacts before).
void placeAndBalance(Grasp& grasp, double total, int contactCount, const CloseHandOptions& options,
                     CloseHandResult& result);

} // namespace prehensile::detail
