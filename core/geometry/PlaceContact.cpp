#include "geometry/PlaceContact.h"

#include "geometry/ContactGeometry.h"
#include "geometry/Kinematics.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace prehensile {

namespace {

std::string millimetres(double metres)
{
    return formatNumber(std::round(std::abs(metres) * 1e7) / 1e4) + " mm";
}

/// The carrier frame of a contact and the thickness its pad takes, or false when there is none.
bool carrierOf(const Grasp& grasp, const ContactRef& ref, Transform2& carrier, const Contact*& contact,
               double& thickness)
{
    if (ref.finger < 0 || ref.finger >= static_cast<int>(grasp.fingers.size())) {
        return false;
    }
    const Finger& finger = grasp.fingers[static_cast<std::size_t>(ref.finger)];
    if (ref.joint < 0) {
        if (ref.contact < 0 || ref.contact >= static_cast<int>(finger.baseContacts.size())) {
            return false;
        }
        carrier = fromPose(finger.base);
        contact = &finger.baseContacts[static_cast<std::size_t>(ref.contact)];
        thickness = contact->surfaceOffset;
        return true;
    }
    if (ref.joint >= static_cast<int>(finger.joints.size())) {
        return false;
    }
    const Link& link = finger.joints[static_cast<std::size_t>(ref.joint)].link;
    if (ref.contact < 0 || ref.contact >= static_cast<int>(link.contacts.size())) {
        return false;
    }
    carrier = fingerFrames(finger).joints[static_cast<std::size_t>(ref.joint)];
    contact = &link.contacts[static_cast<std::size_t>(ref.contact)];
    thickness = link.thickness;
    return true;
}

} // namespace

PadSurface placedPad(const Grasp& grasp, const ContactRef& ref)
{
    Transform2 carrier;
    const Contact* contact = nullptr;
    double thickness = 0.0;
    if (!carrierOf(grasp, ref, carrier, contact, thickness)) {
        return {};
    }
    if (ref.joint < 0) {
        return transformed(padSurface(*contact, thickness), carrier);
    }
    const Link& link =
        grasp.fingers[static_cast<std::size_t>(ref.finger)].joints[static_cast<std::size_t>(ref.joint)].link;
    return transformed(contactSurface(link, *contact), carrier);
}

ContactOnOutline placeContactOnOutline(const Grasp& grasp, const ContactRef& ref, const PlaceContactOptions& options)
{
    ContactOnOutline result;
    const std::string path = contactPath(ref.finger, ref.joint, ref.contact);
    Transform2 carrier;
    const Contact* contact = nullptr;
    double thickness = 0.0;
    if (!carrierOf(grasp, ref, carrier, contact, thickness)) {
        result.message = path + ": no such contact";
        return result;
    }
    const ObjectOutline outline(grasp);
    if (outline.empty()) {
        result.message = path + ": the object has no outline to place the contact on";
        return result;
    }
    const Link* link =
        ref.joint < 0
            ? nullptr
            : &grasp.fingers[static_cast<std::size_t>(ref.finger)].joints[static_cast<std::size_t>(ref.joint)].link;
    const bool onProfile = link != nullptr && !contact->pinned();
    const PadSurface pad =
        transformed(link != nullptr ? contactSurface(*link, *contact) : padSurface(*contact, thickness), carrier);
    result.touch = padGap(pad, outline);
    const double gap = result.touch.gap;
    if (!(std::abs(gap) <= options.maxGap)) {
        result.message =
            path + (gap > 0.0 ? ": its pad does not reach the object: it stays " + millimetres(gap) + " away"
                              : ": its pad goes " + millimetres(gap) + " into the object");
        result.message += " (tolerance " + millimetres(options.maxGap) + ")";
        return result;
    }
    // A pad whose nearest point is its end touches with its edge unless the surfaces are tangent
    // there: that is not a contact the analysis can describe.
    const double mismatch =
        std::acos(std::clamp(-pad.normalAt(result.touch.s).dot(result.touch.nearest.normal), -1.0, 1.0));
    if (mismatch > options.maxNormalMismatch) {
        result.message = path + ": it touches the object with the edge of its pad, the normals " +
                         formatNumber(std::round(mismatch * 180.0 / std::numbers::pi * 100.0) / 100.0) +
                         " deg from opposite (move the contact along its link, or change kappa_f)";
        return result;
    }
    if (onProfile) {
        // A contact on its link's profile moves along its element: only s changes, and the
        // geometry is the element's there (contactOnElement).
        Contact placed = *contact;
        placed.arc = arcOfPadParameter(*link, *contact, result.touch.s);
        placed = contactOnElement(*link, placed);
        placed.kappaObject = result.touch.nearest.curvature;
        result.contact = placed;
        return result;
    }
    // Back to the carrier's frame: the point and the normal of the pad where it touches.
    const Transform2 toCarrier = rigidInverse(carrier);
    const Eigen::Matrix2d r = toCarrier.topLeftCorner<2, 2>();
    const Eigen::Vector2d point = r * result.touch.point + toCarrier.topRightCorner<2, 1>();
    const Eigen::Vector2d normal = r * pad.normalAt(result.touch.s);
    const double sigma = contact->side == Side::Left ? 1.0 : -1.0;
    Contact placed = *contact;
    placed.position = point.x();
    placed.surfaceOffset = sigma * point.y();
    if (placed.surfaceOffset < 0.0) {
        if (placed.surfaceOffset < -tolerances::lengthRounding) {
            result.message = path + ": its pad touches the object across the link axis, on the other side";
            return result;
        }
        placed.surfaceOffset = 0.0;
    }
    placed.normalTilt =
        std::remainder(std::atan2(normal.y(), normal.x()) - sigma * std::numbers::pi / 2.0, 2.0 * std::numbers::pi);
    placed.kappaObject = result.touch.nearest.curvature;
    result.contact = placed;
    return result;
}

} // namespace prehensile
