#pragma once

#include "equilibrium/ForceBalance.h"
#include "mechanics/ParameterPath.h"
#include "model/Grasp.h"

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace prehensile {

/// What happens to a design after its parameters are set, before it is analysed: the same steps
/// for a map's point and an optimiser's (docs/design.md).
struct DesignSteps {
    /// Re-apply the outline's curvatures (contacts whose kappa_o follows it), as sweep's followOutline.
    bool followOutline = false;
    /// Re-close the hand on the object (keepFingersClosed: the contacts back on the outline, the
    /// forces balanced and scaled to the grasp's total). Needs an outline.
    bool reclose = false;
    /// Re-balance the normal forces (balanceForces), so that G^fs = 0; the forces among the
    /// parameters stay within the bounds DesignWorkspace::boundForces gives.
    bool rebalance = false;
};

/// A copy of a grasp with parameters resolved in it by their file paths. A kappa_o among them is
/// set by hand: it stops following the outline (as in a sweep). Not copyable: the references
/// point into its grasp.
class DesignWorkspace {
public:
    DesignWorkspace(const Grasp& grasp, const std::vector<std::string>& paths);
    DesignWorkspace(const DesignWorkspace&) = delete;
    DesignWorkspace& operator=(const DesignWorkspace&) = delete;

    const std::vector<ParameterResolution>& parameters() const { return parameters_; }
    /// Whether one of the parameters is a value of the object outline.
    bool outlineParameter() const;
    /// Bounds (lower, upper; one pair per path, in their order) that a re-balance keeps each
    /// normal force among the parameters within (the optimiser's: a force it sets and the
    /// balance moves stays within them). Other parameters' pairs are not used.
    void boundForces(std::span<const std::pair<double, double>> bounds);

    /// Sets the values (one per path) and applies the steps. Returns the grasp to analyse: this
    /// workspace's own, or `moved` when re-closing or re-balancing made a new one; null when there
    /// is none, with why (an outline of no size, a hand that cannot close, forces that cannot balance).
    /// invalidValue (when given) is set when the values themselves are refused (an outline of no
    /// size), rather than a step failing for them.
    const Grasp* apply(std::span<const double> values, const DesignSteps& steps, std::optional<Grasp>& moved,
                       std::string* why = nullptr, bool* invalidValue = nullptr);

private:
    Grasp grasp_;
    std::vector<ParameterResolution> parameters_;
    std::vector<std::string> paths_;
    BalanceOptions balance_;
};

/// Why parameters at these paths cannot be set in the grasp with these steps, naming the path
/// ("fingers[3]: the grasp has 2 fingers ..."), a path given twice, an outline value or re-closing
/// without an outline; empty when they can.
std::string checkDesignParameters(const Grasp& grasp, const std::vector<std::string>& paths, const DesignSteps& steps);

/// Every scalar parameter of the grasp a map or the optimiser can take, by path: for each finger
/// its base, each joint's stiffness, q0 and length, each contact's curvatures, normal force,
/// surface stiffness (diagonal), friction, position, offset and tilt; then the object's pose and
/// its outline's values. In the order of the file.
std::vector<std::string> designParameterPaths(const Grasp& grasp);

/// The values an outline of this kind has, by path: its sizes, then its placement.
std::vector<std::string> outlineParameterPaths(OutlineKind kind);

} // namespace prehensile
