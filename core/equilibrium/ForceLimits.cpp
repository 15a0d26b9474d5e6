#include "equilibrium/ForceLimits.h"

#include "model/PartPath.h"
#include "model/Validation.h"

#include <algorithm>
#include <limits>

namespace prehensile {

ForceLimits forceLimits(const std::vector<ContactRef>& contacts, const BalanceOptions& options)
{
    const auto n = static_cast<Eigen::Index>(contacts.size());
    ForceLimits out;
    out.lower = Eigen::VectorXd::Constant(n, options.minimumForce);
    out.upper = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    for (const ForceBound& bound : options.forceBounds) {
        const std::string path = contactPath(bound.contact.finger, bound.contact.joint, bound.contact.contact);
        const auto it = std::find_if(contacts.begin(), contacts.end(), [&bound](const ContactRef& c) {
            return c.finger == bound.contact.finger && c.joint == bound.contact.joint &&
                   c.contact == bound.contact.contact;
        });
        if (it == contacts.end()) {
            out.error = path + ": the grasp has no such contact to bound the normal force of";
            return out;
        }
        if (!(bound.lower <= bound.upper) || !std::isfinite(bound.lower) || !std::isfinite(bound.upper)) {
            out.error = path + ".normal_force: expected finite bounds, the lower not above the upper, got " +
                        formatNumber(bound.lower) + " and " + formatNumber(bound.upper) + " N";
            return out;
        }
        if (bound.upper < options.minimumForce) {
            out.error = path + ".normal_force: its upper bound " + formatNumber(bound.upper) +
                        " N is below the minimum normal force of " + formatNumber(options.minimumForce) + " N";
            return out;
        }
        const Eigen::Index c = it - contacts.begin();
        out.lower(c) = std::max(out.lower(c), bound.lower);
        out.upper(c) = std::min(out.upper(c), bound.upper);
        out.bounded.push_back(c);
    }
    std::sort(out.bounded.begin(), out.bounded.end());
    out.bounded.erase(std::unique(out.bounded.begin(), out.bounded.end()), out.bounded.end());
    return out;
}

std::string boundsText(const std::vector<ContactRef>& contacts, const ForceLimits& limits)
{
    std::string text;
    for (const Eigen::Index c : limits.bounded) {
        const ContactRef& ref = contacts[static_cast<std::size_t>(c)];
        text += (text.empty() ? " with " : ", ") + contactPath(ref.finger, ref.joint, ref.contact) + " within " +
                formatNumber(limits.lower(c)) + " to " + formatNumber(limits.upper(c)) + " N";
    }
    return text;
}

} // namespace prehensile
