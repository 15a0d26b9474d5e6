#pragma once
// The one home of every value of a contact that follows something else (docs/analysis.md,
// "Where a contact lies"): the geometry and material of a contact that lies on its link's profile,
// and the kappa_o of a contact that follows the object outline. The editor, the CLI, the file
// loader, closing, the maps, the optimiser and Python call deriveContactGeometry; every edit by
// hand goes through setByHand (or keepHandEdits), so that a value set by hand stops following.

#include "geometry/LinkSurface.h"
#include "model/ContactRef.h"
#include "model/Grasp.h"

#include <string>
#include <vector>

namespace prehensile {

/// The pad parameter (PadSurface's, along its normal turned by +pi/2) of a contact's arc parameter
/// s on its element (contactSurface, LinkSurface.h). A contact's s runs away from the joint: on a
/// box face from the joint end, on a segment from its midpoint.
double padParameter(const Link& link, const Contact& contact);
/// The arc parameter s of a contact on the element at the pad parameter u (padParameter's inverse).
double arcOfPadParameter(const Link& link, const Contact& contact, double u);

/// The material a contact on that element takes: the segment's own, else the link's surface.
const SurfaceMaterial& elementMaterial(const Link& link, const Contact& contact);

/// The contact's values derived from its element at its arc parameter (position, side, surface
/// offset, normal tilt, kappa_f and the material), with forces and kappa_o kept. At s = 0 on a
/// segment exactly the segment's stored values, bit for bit. A pinned contact, or one whose
/// element does not exist, is returned as it is.
Contact contactOnElement(const Link& link, const Contact& contact);

/// A contact that lies on `link`'s segment k (or box face, k = -1, on `side`) at s, with the
/// material of the element and the rest of `like` (forces, kappa_o and whether it follows the
/// outline).
Contact contactOn(const Link& link, int segment, Side side, double s, const Contact& like = {});

/// The migration to format version 7 (docs/file-format.md): each pinned contact of the link
/// becomes a contact on a new profile segment equal to its pad (padSurface: half length half the
/// link's thickness, at most a quarter turn), at s = 0, so that it analyses exactly as before. The
/// link's surface material is that of its first contact; a segment whose contact's material
/// differs has its own. A link of thickness 0 (a pad of no width) keeps its contacts pinned.
void padsToProfile(Link& link);

/// One derived value that deriveContactGeometry changed: the contact, the file's key, its value
/// before and after (for "side" 0 left, 1 right; for "surface_stiffness", "rigid" and
/// "contact_model" 0 and 1: it differed).
struct DerivedChange {
    ContactRef ref;
    std::string field;
    double before = 0.0;
    double after = 0.0;
};

/// For every contact on a profile element, its geometry and material from the element
/// (contactOnElement); then for every contact that follows the outline, kappa_o from the outline
/// at its nearest outline point (without an outline, kappa_o is kept). Returns whether any value
/// changed; with `changes`, appends each change.
bool deriveContactGeometry(Grasp& grasp, std::vector<DerivedChange>* changes = nullptr);

/// Which value of a contact is set by hand.
enum class ContactValue { Geometry, KappaObject, Material, Force };

/// The rule "a value set by hand stops following": a kappa_o set by hand stops following the
/// outline; a geometry value (position, side, surface offset, normal tilt, kappa_f) or a material
/// value (S_p, rigid axes, friction, contact model) of a contact on a profile element pins the
/// contact where it is, keeping every value it has. Forces never follow anything.
void setByHand(Contact& contact, ContactValue value);

/// The same rule for an edit given as the contact before and after it: every value that differs
/// and still follows is taken as set by hand. An edit that moves the contact on its element
/// (changes where it lies) or changes whether kappa_o follows is not one.
void keepHandEdits(const Contact& before, Contact& after);

} // namespace prehensile
