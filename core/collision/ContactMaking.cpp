#include "collision/ContactMaking.h"

#include "collision/CloseHandExplain.h"
#include "collision/CollisionBodies.h"
#include "geometry/ContactGeometry.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "geometry/OutlineContacts.h"
#include "geometry/PlaceContact.h"
#include "geometry/PlacedContacts.h"
#include "mechanics/Actuation.h"
#include "model/Validation.h"

#include <box2d/b2_distance.h>

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

namespace prehensile::detail {

double totalForce(const Grasp& grasp, int& count)
{
    double total = 0.0;
    count = 0;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        total += pc.contact->normalForce;
        ++count;
    }
    return total;
}

void copySurface(const Grasp& grasp, Contact& c)
{
    for (const PlacedContact& pc : placedContacts(grasp)) {
        c.surfaceStiffness = pc.contact->surfaceStiffness;
        c.rigid = pc.contact->rigid;
        return;
    }
    c.surfaceStiffness = Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal();
}

std::optional<SurfaceGap> elementTouch(const PadSurface& local, const Transform2& frame, const ObjectOutline& outline,
                                       double tolerance)
{
    const PadSurface pad = transformed(local, frame);
    const SurfaceGap g = padGap(pad, outline);
    if (!(std::abs(g.gap) <= tolerance)) {
        return std::nullopt;
    }
    const double mismatch = std::acos(std::clamp(-pad.normalAt(g.s).dot(g.nearest.normal), -1.0, 1.0));
    if (mismatch > PlaceContactOptions{}.maxNormalMismatch) {
        return std::nullopt;
    }
    return g;
}

void makeAndBreakContacts(const Grasp& input, Link& link, const Transform2& frame, const ObjectOutline& outline,
                          double tolerance, double normalForce, CloseHandResult& result)
{
    struct Element {
        int segment = -1; ///< -1: a box face
        Side side = Side::Left;
        PadSurface surface;
        std::optional<SurfaceGap> touch;
    };
    std::vector<Element> elements;
    for (std::size_t k = 0; k < link.profile.size(); ++k) {
        elements.push_back({static_cast<int>(k), link.profile[k].side, segmentSurface(link.profile[k]), {}});
    }
    if (link.length > 0.0 && link.thickness > 0.0) {
        elements.push_back({-1, Side::Left, faceSurface(link, Side::Left), {}});
        elements.push_back({-1, Side::Right, faceSurface(link, Side::Right), {}});
    }
    for (Element& e : elements) {
        e.touch = elementTouch(e.surface, frame, outline, tolerance);
    }
    const auto elementOf = [&](const Contact& c) -> const Element* {
        for (const Element& e : elements) {
            if (c.on == ContactPlace::Segment ? e.segment == c.segment
                                              : (c.on == ContactPlace::BoxFace && e.segment < 0 && e.side == c.side)) {
                return &e;
            }
        }
        return nullptr;
    };
    const std::size_t before = link.contacts.size();
    std::erase_if(link.contacts, [&](const Contact& c) {
        if (c.pinned()) {
            return false;
        }
        const Element* e = elementOf(c);
        return e == nullptr || !e->touch;
    });
    result.removedContacts += static_cast<int>(before - link.contacts.size());
    const auto contactPoint = [&](const Contact& c) {
        return Eigen::Vector2d((frame * contactFrameOnLink(c)).topRightCorner<2, 1>());
    };
    for (const Element& e : elements) {
        if (!e.touch || static_cast<int>(link.contacts.size()) >= GraspLimits::maxContactsPerLink) {
            continue;
        }
        const bool taken = std::any_of(link.contacts.begin(), link.contacts.end(), [&](const Contact& c) {
            return (!c.pinned() && elementOf(c) == &e) ||
                   (contactPoint(c) - e.touch->point).norm() < std::max(link.thickness, tolerance);
        });
        if (taken) {
            continue;
        }
        const bool ownMaterial =
            e.segment >= 0 && link.profile[static_cast<std::size_t>(e.segment)].material.has_value();
        if (!ownMaterial && link.surface == SurfaceMaterial{}) {
            // A link surface with no material of its own takes the grasp's, as a created contact
            // always did (copySurface), so that the contacts it carries keep it.
            Contact surface;
            copySurface(input, surface);
            link.surface.surfaceStiffness = surface.surfaceStiffness;
            link.surface.rigid = surface.rigid;
        }
        Contact like;
        like.kappaObject = e.touch->nearest.curvature;
        like.kappaObjectFromOutline = true;
        like.normalForce = normalForce;
        Contact probe;
        probe.on = e.segment < 0 ? ContactPlace::BoxFace : ContactPlace::Segment;
        probe.segment = std::max(0, e.segment);
        probe.side = e.side;
        const double s = arcOfPadParameter(link, probe, e.touch->s);
        link.contacts.push_back(contactOn(link, e.segment, e.side, s, like));
        ++result.createdContacts;
    }
}

void placeAndBalance(Grasp& grasp, double total, int contactCount, const CloseHandOptions& options,
                     CloseHandResult& result)
{
    PlaceContactOptions place;
    place.maxGap = options.touchTolerance;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        const ContactOnOutline placed = placeContactOnOutline(grasp, pc.ref, place);
        if (placed.contact) {
            *contactAt(grasp, pc.ref) = *placed.contact;
        } else {
            result.problems.push_back(placed.message);
        }
    }

    // Contacts that follow the outline take kappa_o exactly as the editor derives it (at the outline
    // point nearest the contact point): the same number as the touch's to rounding, and then the
    // stored and the derived value are one.
    deriveContactGeometry(grasp);

    if (options.balance && result.problems.empty()) {
        int count = 0;
        totalForce(grasp, count);
        const double squeeze = options.squeeze > 0.0 ? options.squeeze : (contactCount > 0 ? total : count * 1.0);
        const ForceBalance balanced = balanceForces(grasp, options.balanceOptions);
        if (!balanced.balanced) {
            result.problems.push_back("forces: " + balanced.error);
        } else if (anyForcesFromActuation(grasp)) {
            grasp = *balanced.grasp; // the actuation sets the squeeze: the others balance around it
        } else {
            const double sum = balanced.forces.sum();
            // Balanced forces scale as a whole and stay balanced to their relative rounding, as long as
            // every force, and its products with the grasp's lengths, remain normal doubles.
            constexpr double smallestForce = 1e-280;
            const double weakest = balanced.forces.minCoeff() * (squeeze / sum);
            const ScaledForces scaled = scaleInternalForce(*balanced.grasp, squeeze / sum);
            if (scaled.grasp && !(weakest >= smallestForce)) {
                result.problems.push_back("forces: a squeeze of " + formatNumber(squeeze) +
                                          " N leaves a normal force of " + formatRounded(weakest) + " N, below " +
                                          formatNumber(smallestForce) +
                                          " N, where a double no longer keeps the forces balanced to their relative "
                                          "precision; squeeze at least " +
                                          formatRounded(squeeze * (smallestForce / weakest)) + " N");
                grasp = *balanced.grasp;
            } else if (scaled.grasp) {
                grasp = *scaled.grasp;
            } else {
                result.problems.push_back("forces: " + scaled.message);
                grasp = *balanced.grasp;
            }
        }
    }
}

} // namespace prehensile::detail
