#include "geometry/OutlineContacts.h"

#include "geometry/PlacedContacts.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace prehensile {

std::vector<ContactOutlinePoint> outlineCurvatureAtContacts(const Grasp& grasp)
{
    const ObjectOutline outline(grasp);
    std::vector<ContactOutlinePoint> out;
    if (outline.empty()) {
        return out;
    }
    for (const PlacedContact& pc : placedContacts(grasp)) {
        out.push_back({pc.ref, outline.closestPoint(pc.point())});
    }
    return out;
}

namespace {

/// One candidate placement of the contact.
struct Placement {
    double t = 0.0;
    OutlinePoint touch;
    double residual = 0.0;
    Contact contact;
    bool valid = false;
};

double wrapAngle(double a)
{
    return std::remainder(a, 2.0 * std::numbers::pi);
}

/// Bisection for a sign change of f on [lo, hi].
double bisect(const std::function<double(double)>& f, double lo, double hi)
{
    double flo = f(lo);
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) {
            break;
        }
        const double fm = f(mid);
        if ((fm < 0.0) == (flo < 0.0)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

} // namespace

SnapResult snapContactToOutline(const Grasp& grasp, const ContactRef& ref, const SnapOptions& options)
{
    SnapResult result;
    const std::string path = contactPath(ref.finger, ref.joint, ref.contact);
    const ObjectOutline outline(grasp);
    if (outline.empty()) {
        result.message = path + ": the object has no outline to snap to";
        return result;
    }
    const std::vector<PlacedContact> placed = placedContacts(grasp);
    const auto found = std::find_if(placed.begin(), placed.end(), [&](const PlacedContact& pc) {
        return pc.ref.finger == ref.finger && pc.ref.joint == ref.joint && pc.ref.contact == ref.contact;
    });
    if (found == placed.end()) {
        result.message = path + ": no such contact";
        return result;
    }
    const Contact& contact = *found->contact;
    const double linkLength = ref.joint < 0 ? std::numeric_limits<double>::infinity()
                                            : grasp.fingers[static_cast<std::size_t>(ref.finger)]
                                                  .joints[static_cast<std::size_t>(ref.joint)]
                                                  .link.length;
    // Work in the carrier (link) frame: the surface centre slides on the line y = centreY.
    const Transform2 toLink = rigidInverse(found->carrier);
    const Eigen::Matrix2d rotationToLink = toLink.topLeftCorner<2, 2>();
    const double sigma = contact.side == Side::Left ? 1.0 : -1.0;
    const double rho = contact.kappaFinger != 0.0 ? 1.0 / contact.kappaFinger : 0.0;
    const double centreY = sigma * (contact.surfaceOffset - rho * std::cos(contact.normalTilt));

    auto local = [&](double t, OutlinePoint& q, Eigen::Vector2d& centre) {
        q = outline.pointAt(t);
        const Eigen::Vector2d point = rotationToLink * q.point + toLink.topRightCorner<2, 1>();
        const Eigen::Vector2d normal = rotationToLink * q.normal;
        centre = point + rho * normal; // c(q) = q + n_o(q) / kappa_f
        return centre.y() - centreY;
    };
    auto h = [&](double t) {
        OutlinePoint q;
        Eigen::Vector2d c;
        return local(t, q, c);
    };
    auto place = [&](double t) {
        Placement p;
        p.t = t;
        Eigen::Vector2d centre;
        p.residual = std::abs(local(t, p.touch, centre));
        const Eigen::Vector2d normal = -(rotationToLink * p.touch.normal); // n_f = -n_o, link frame
        const Eigen::Vector2d surface = Eigen::Vector2d(centre.x(), centreY) + rho * normal;
        p.contact = contact;
        p.contact.position = surface.x();
        p.contact.surfaceOffset = std::max(0.0, sigma * surface.y());
        p.contact.normalTilt = wrapAngle(std::atan2(normal.y(), normal.x()) - sigma * std::numbers::pi / 2.0);
        if (contact.kappaObjectFromOutline) {
            p.contact.kappaObject = p.touch.curvature;
        }
        const double slack = tolerances::lengthRounding;
        p.valid = std::abs(p.contact.normalTilt) < std::numbers::pi / 2.0 && sigma * surface.y() >= -slack &&
                  surface.x() >= -slack && surface.x() <= linkLength + slack;
        if (p.valid) {
            p.contact.position = std::clamp(p.contact.position, 0.0, linkLength);
        }
        return p;
    };

    // Sample h round the outline; refine sign changes (crossings) and minima of |h| (tangencies).
    constexpr int perPiece = 48;
    const int count = static_cast<int>(outline.parameterEnd()) * perPiece;
    const double dt = 1.0 / perPiece;
    std::vector<double> samples(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
        samples[static_cast<std::size_t>(k)] = h(k * dt);
    }
    std::vector<Placement> candidates;
    auto at = [&](int k) { return samples[static_cast<std::size_t>((k % count + count) % count)]; };
    for (int k = 0; k < count; ++k) {
        const double a = at(k);
        const double b = at(k + 1);
        if (a == 0.0) {
            candidates.push_back(place(k * dt));
        } else if ((a < 0.0) != (b < 0.0) && b != 0.0) {
            candidates.push_back(place(bisect(h, k * dt, (k + 1) * dt)));
        }
        if (std::abs(a) <= std::abs(at(k - 1)) && std::abs(a) < std::abs(at(k + 1))) {
            // Minimum of |h|: bisect on the sign of its slope (exact to rounding, unlike a search on |h|).
            const double eps = tolerances::bisectionStep * dt;
            auto slope = [&](double t) { return std::abs(h(t + eps)) - std::abs(h(t - eps)); };
            const double lo = (k - 1) * dt;
            const double hi = (k + 1) * dt;
            const double t = slope(lo) < 0.0 && slope(hi) > 0.0 ? bisect(slope, lo, hi) : k * dt;
            candidates.push_back(place(t));
        }
    }
    const Placement* best = nullptr;
    double nearestResidual = std::numeric_limits<double>::infinity();
    for (const Placement& p : candidates) {
        if (!p.valid) {
            continue;
        }
        nearestResidual = std::min(nearestResidual, p.residual);
        if (p.residual > options.maxResidual) {
            continue;
        }
        if (best == nullptr || std::abs(p.contact.position - contact.position) +
                                       std::abs(p.contact.normalTilt) * tolerances::tiltTieBreak <
                                   std::abs(best->contact.position - contact.position) +
                                       std::abs(best->contact.normalTilt) * tolerances::tiltTieBreak) {
            best = &p;
        }
    }
    if (best == nullptr) {
        result.message = path + ": no place along its link lets the surface touch the outline with opposite normals";
        if (std::isfinite(nearestResidual)) {
            result.message += " (it stays " + formatNumber(std::round(nearestResidual * 1e7) / 1e4) + " mm away)";
        }
        result.residual = nearestResidual;
        return result;
    }
    result.contact = best->contact;
    result.touch = best->touch;
    result.residual = best->residual;
    return result;
}

} // namespace prehensile
