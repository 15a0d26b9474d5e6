#pragma once

#include "geometry/Transform2.h"
#include "model/ContactRef.h"
#include "model/Grasp.h"

#include <vector>

namespace prehensile {

/// A contact with its frames in the base frame, in the order of the analysis: finger by finger,
/// the base (palm) contacts first, then link by link.
struct PlacedContact {
    ContactRef ref;
    const Contact* contact = nullptr;
    Transform2 carrier = Transform2::Identity();     ///< frame of the link (or finger base) that carries it
    Transform2 fingerFrame = Transform2::Identity(); ///< Lf: origin on the link surface, x the outward normal

    Eigen::Vector2d point() const { return fingerFrame.topRightCorner<2, 1>(); }
    Eigen::Vector2d normal() const { return fingerFrame.topLeftCorner<2, 1>(); }
};

/// Every contact of the grasp in its drawn configuration. The pointers refer into `grasp`.
std::vector<PlacedContact> placedContacts(const Grasp& grasp);

/// The contact a reference names, or nullptr when there is none.
const Contact* contactAt(const Grasp& grasp, const ContactRef& ref);
Contact* contactAt(Grasp& grasp, const ContactRef& ref);

} // namespace prehensile
