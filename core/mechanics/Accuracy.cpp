// The accuracy estimate of an analysis: the rounding the solves and the geometry leave in H^fs,
// and the words that say what costs the digits.

#include "mechanics/detail/FingerSolve.h"
#include "model/Validation.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace prehensile::detail {

namespace {

/// A bound on the distance from the base origin of every point the analysis places (bases, joint
/// origins, contacts, the object frame), m: lever arms are differences of such coordinates. A
/// link's length moves the joints after it only; the far end of the last link is no coordinate.
double coordinateReach(const Grasp& grasp)
{
    auto contactReach = [](const std::vector<Contact>& contacts) {
        double along = 0.0;
        for (const Contact& c : contacts) {
            along = std::max(along, std::abs(c.position) + std::abs(c.surfaceOffset));
        }
        return along;
    };
    // sqrt(x^2 + y^2), within an ulp of hypot's at a fraction of its cost, but where it overflows
    const auto distance = [](double x, double y) {
        const double d = std::sqrt(x * x + y * y);
        return d < std::numeric_limits<double>::infinity() ? d : std::hypot(x, y);
    };
    double reach = distance(grasp.objectPose.x, grasp.objectPose.y);
    for (const Finger& f : grasp.fingers) {
        double origin = distance(f.base.x, f.base.y); // of the joint being placed
        reach = std::max(reach, origin + contactReach(f.baseContacts));
        for (const Joint& j : f.joints) {
            if (j.type == JointType::Prismatic) {
                origin += std::abs(j.initialValue);
            }
            // The thickness is the layout's only: the mechanics place contacts by surface_offset.
            reach = std::max(reach, origin + contactReach(j.link.contacts));
            origin += std::abs(j.link.length);
        }
    }
    return reach;
}

} // namespace

void estimateAccuracy(const Grasp& grasp, double solveRoundoff, double termSize, double size, double zeroBand,
                      double lambdaScale, Analysis& a)
{
    constexpr double eps = std::numeric_limits<double>::epsilon();
    const double reach = coordinateReach(grasp);
    const double geometry = reach / size; // lever arms keep log10(size / (eps reach)) digits
    const double fromSolve = eps * solveRoundoff;
    const double fromGeometry = eps * geometry * termSize;
    AnalysisAccuracy& acc = a.accuracy;
    acc.stiffnessError = fromSolve + fromGeometry;
    auto digitsOf = [&](double value) {
        if (!(acc.stiffnessError > 0.0)) {
            return 16.0;
        }
        return std::clamp(std::log10(std::abs(value) / acc.stiffnessError), 0.0, 16.0);
    };
    acc.digits = digitsOf(lambdaScale);
    acc.lambdaMinDigits = digitsOf(a.eigenvalues(0));
    // A lambda_1 that is zero within the verdict's tolerance (a marginal grasp) has no digits of
    // its own to lose; one outside it should keep a few.
    const bool lambdaMinShort = std::abs(a.eigenvalues(0)) > zeroBand && acc.lambdaMinDigits < 3.0;
    if (acc.digits >= accuracyWarningDigits && !lambdaMinShort) {
        return;
    }
    char head[160];
    std::snprintf(head, sizeof head,
                  "H^fs keeps about %.0f significant digits and lambda_1 about %.0f (rounding error up to %s)",
                  std::floor(acc.digits), std::floor(acc.lambdaMinDigits), formatNumber(acc.stiffnessError).c_str());
    std::string why;
    if (!std::isfinite(acc.stiffnessError)) {
        why = "a stiffness or force is too large for its rounding to be bounded in a double (a surface stiffness "
              "near 1e300?): use a smaller one, or make the axis rigid";
    } else if (fromGeometry >= fromSolve) {
        why = "the grasp lies up to " + formatNumber(reach) + " m from the base origin, " + formatNumber(geometry) +
              " times its own size of " + formatNumber(size) +
              " m, and every lever arm is a difference of such coordinates: put the base origin near the grasp";
    } else {
        why = "a finger's U_ww spans too many orders of magnitude (stiffnesses or curvatures far apart, such as a "
              "very stiff surface on a soft joint), and the Schur complement U_ee - U_ew U_ww^-1 U_we cancels";
    }
    acc.warning = std::string(head) + ": " + why;
}

} // namespace prehensile::detail
