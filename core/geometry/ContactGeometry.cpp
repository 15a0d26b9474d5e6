#include "geometry/ContactGeometry.h"

#include "geometry/Kinematics.h"
#include "geometry/ObjectOutline.h"
#include "geometry/PlacedContacts.h"

#include <cmath>
#include <numbers>

namespace prehensile {

namespace {

double sideSign(Side side)
{
    return side == Side::Left ? 1.0 : -1.0;
}

bool onExistingElement(const Link& link, const Contact& c)
{
    return c.on == ContactPlace::BoxFace || (c.on == ContactPlace::Segment && c.segment >= 0 &&
                                             static_cast<std::size_t>(c.segment) < link.profile.size());
}

void takeMaterial(Contact& c, const SurfaceMaterial& m)
{
    c.surfaceStiffness = m.surfaceStiffness;
    c.rigid = m.rigid;
    c.friction = m.friction;
    c.model = m.model;
}

bool sameMaterial(const Contact& a, const Contact& b)
{
    return a.surfaceStiffness == b.surfaceStiffness && a.rigid == b.rigid && a.friction == b.friction &&
           a.model == b.model;
}

bool sameGeometry(const Contact& a, const Contact& b)
{
    return a.position == b.position && a.side == b.side && a.surfaceOffset == b.surfaceOffset &&
           a.normalTilt == b.normalTilt && a.kappaFinger == b.kappaFinger;
}

void note(std::vector<DerivedChange>* changes, const ContactRef& ref, const char* field, double before, double after)
{
    if (changes != nullptr && !(before == after)) {
        changes->push_back({ref, field, before, after});
    }
}

/// Records every derived value of `after` that differs from `before`.
void noteChanges(std::vector<DerivedChange>* changes, const ContactRef& ref, const Contact& before,
                 const Contact& after)
{
    note(changes, ref, "position", before.position, after.position);
    note(changes, ref, "side", before.side == Side::Left ? 0.0 : 1.0, after.side == Side::Left ? 0.0 : 1.0);
    note(changes, ref, "surface_offset", before.surfaceOffset, after.surfaceOffset);
    note(changes, ref, "normal_tilt", before.normalTilt, after.normalTilt);
    note(changes, ref, "kappa_f", before.kappaFinger, after.kappaFinger);
    note(changes, ref, "surface_stiffness", 0.0, before.surfaceStiffness == after.surfaceStiffness ? 0.0 : 1.0);
    note(changes, ref, "rigid", 0.0, before.rigid == after.rigid ? 0.0 : 1.0);
    note(changes, ref, "friction", before.friction, after.friction);
    note(changes, ref, "contact_model", 0.0, before.model == after.model ? 0.0 : 1.0);
}

/// kappa_o of every contact that follows the outline, from the outline at its nearest point.
bool applyOutlineCurvatures(Grasp& grasp, std::vector<DerivedChange>* changes)
{
    // Only the contacts that follow the outline need its nearest point (on every edit, hence on
    // every drag move: 1,408 closest-point searches on a 256-vertex outline were a third of one).
    bool any = false;
    for (const Finger& f : grasp.fingers) {
        for (const Contact& c : f.baseContacts) {
            any = any || c.kappaObjectFromOutline;
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                any = any || c.kappaObjectFromOutline;
            }
        }
    }
    if (!any) {
        return false;
    }
    const ObjectOutline outline(grasp);
    if (outline.empty()) {
        return false;
    }
    bool changed = false;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        Contact* contact = contactAt(grasp, pc.ref);
        if (contact == nullptr || !contact->kappaObjectFromOutline) {
            continue;
        }
        const double curvature = outline.closestPoint(pc.point()).curvature;
        if (contact->kappaObject != curvature) {
            note(changes, pc.ref, "kappa_o", contact->kappaObject, curvature);
            contact->kappaObject = curvature;
            changed = true;
        }
    }
    return changed;
}

} // namespace

double padParameter(const Link& link, const Contact& contact)
{
    // The pad's tangent (its normal turned by +pi/2) points to the joint on the left side and away
    // from it on the right.
    const double away = contact.side == Side::Left ? -1.0 : 1.0;
    if (contact.on == ContactPlace::BoxFace) {
        return away * (contact.arc - 0.5 * link.length);
    }
    if (contact.on == ContactPlace::Segment && onExistingElement(link, contact)) {
        const Side side = link.profile[static_cast<std::size_t>(contact.segment)].side;
        return (side == Side::Left ? -1.0 : 1.0) * contact.arc;
    }
    return 0.0;
}

double arcOfPadParameter(const Link& link, const Contact& contact, double u)
{
    if (contact.on == ContactPlace::BoxFace) {
        return (contact.side == Side::Left ? -u : u) + 0.5 * link.length;
    }
    if (contact.on == ContactPlace::Segment && onExistingElement(link, contact)) {
        return link.profile[static_cast<std::size_t>(contact.segment)].side == Side::Left ? -u : u;
    }
    return 0.0;
}

const SurfaceMaterial& elementMaterial(const Link& link, const Contact& contact)
{
    if (contact.on == ContactPlace::Segment && onExistingElement(link, contact)) {
        const ProfileSegment& s = link.profile[static_cast<std::size_t>(contact.segment)];
        if (s.material) {
            return *s.material;
        }
    }
    return link.surface;
}

Contact contactOnElement(const Link& link, const Contact& contact)
{
    if (contact.pinned() || !onExistingElement(link, contact)) {
        return contact;
    }
    Contact c = contact;
    takeMaterial(c, elementMaterial(link, contact));
    if (contact.on == ContactPlace::BoxFace) {
        c.position = contact.arc;
        c.surfaceOffset = 0.5 * std::max(0.0, link.thickness);
        c.normalTilt = 0.0;
        c.kappaFinger = 0.0;
        return c;
    }
    const ProfileSegment& segment = link.profile[static_cast<std::size_t>(contact.segment)];
    const Contact mid = segmentMidpoint(segment);
    c.side = mid.side;
    c.kappaFinger = mid.kappaFinger;
    if (contact.arc == 0.0) {
        c.position = mid.position; // exactly as stored: a migrated pad analyses as it did
        c.surfaceOffset = mid.surfaceOffset;
        c.normalTilt = mid.normalTilt;
        return c;
    }
    const PadSurface pad = segmentSurface(segment);
    const double u = padParameter(link, contact);
    const Eigen::Vector2d p = pad.pointAt(u);
    const Eigen::Vector2d n = pad.normalAt(u);
    const double sign = sideSign(segment.side);
    c.position = p.x();
    c.surfaceOffset = sign * p.y();
    c.normalTilt = std::remainder(std::atan2(n.y(), n.x()) - sign * std::numbers::pi / 2.0, 2.0 * std::numbers::pi);
    return c;
}

Contact contactOn(const Link& link, int segment, Side side, double s, const Contact& like)
{
    Contact c = like;
    c.on = segment < 0 ? ContactPlace::BoxFace : ContactPlace::Segment;
    c.segment = segment < 0 ? 0 : segment;
    c.side = side;
    c.arc = s;
    return contactOnElement(link, c);
}

void padsToProfile(Link& link)
{
    if (!(link.thickness > 0.0)) {
        return;
    }
    bool first = true;
    for (Contact& c : link.contacts) {
        if (!c.pinned() || link.profile.size() >= static_cast<std::size_t>(GraspLimits::maxSegmentsPerLink)) {
            continue;
        }
        const SurfaceMaterial material{c.surfaceStiffness, c.rigid, c.friction, c.model};
        if (first && link.profile.empty()) {
            link.surface = material;
        }
        first = false;
        const PadSurface pad = padSurface(c, link.thickness);
        ProfileSegment s;
        s.side = c.side;
        s.position = c.position;
        s.surfaceOffset = c.surfaceOffset;
        s.normalTilt = c.normalTilt;
        s.kappaFinger = c.kappaFinger;
        s.halfLength = pad.halfWidth;
        if (!(material == link.surface)) {
            s.material = material;
        }
        c.on = ContactPlace::Segment;
        c.segment = static_cast<int>(link.profile.size());
        c.arc = 0.0;
        link.profile.push_back(s);
    }
}

bool deriveContactGeometry(Grasp& grasp, std::vector<DerivedChange>* changes)
{
    bool changed = false;
    for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
        Finger& finger = grasp.fingers[f];
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            Link& link = finger.joints[j].link;
            for (std::size_t k = 0; k < link.contacts.size(); ++k) {
                Contact& c = link.contacts[k];
                if (c.pinned()) {
                    continue;
                }
                const Contact derived = contactOnElement(link, c);
                if (!sameGeometry(derived, c) || !sameMaterial(derived, c)) {
                    noteChanges(changes, {static_cast<int>(f), static_cast<int>(j), static_cast<int>(k)}, c, derived);
                    c = derived;
                    changed = true;
                }
            }
        }
    }
    return applyOutlineCurvatures(grasp, changes) || changed;
}

void setByHand(Contact& contact, ContactValue value)
{
    switch (value) {
    case ContactValue::KappaObject:
        contact.kappaObjectFromOutline = false;
        return;
    case ContactValue::Geometry:
    case ContactValue::Material:
        contact.on = ContactPlace::Pinned;
        contact.segment = 0;
        contact.arc = 0.0;
        return;
    case ContactValue::Force:
        return;
    }
}

void keepHandEdits(const Contact& before, Contact& after)
{
    if (after.kappaObject != before.kappaObject && after.kappaObjectFromOutline == before.kappaObjectFromOutline) {
        setByHand(after, ContactValue::KappaObject);
    }
    const bool moved = after.on != before.on || after.segment != before.segment || after.arc != before.arc;
    if (!after.pinned() && !moved) {
        if (!sameGeometry(before, after)) {
            setByHand(after, ContactValue::Geometry);
        } else if (!sameMaterial(before, after)) {
            setByHand(after, ContactValue::Material);
        }
    }
}

} // namespace prehensile
