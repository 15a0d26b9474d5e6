#pragma once

#include "equilibrium/ForceBalance.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace prehensile {

/// Each contact's least and greatest balanced normal force: the minimum force, narrowed by
/// BalanceOptions::forceBounds.
struct ForceLimits {
    Eigen::VectorXd lower;             ///< N
    Eigen::VectorXd upper;             ///< N; +infinity where a force has no bound
    std::vector<Eigen::Index> bounded; ///< the contacts with bounds, ascending
    std::string error;                 ///< a bound that names no contact of these, or cannot hold; empty when fine
};

/// The limits of the contacts (in the order of contactWrenches) under the options.
ForceLimits forceLimits(const std::vector<ContactRef>& contacts, const BalanceOptions& options);

/// " with fingers[0].joints[0].contacts[0] within 3 to 3.5 N, ..." for the bounded contacts.
std::string boundsText(const std::vector<ContactRef>& contacts, const ForceLimits& limits);

} // namespace prehensile
