#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <string>
#include <string_view>
#include <vector>

namespace prehensile {

/// A sensitivity with what a designer ranks it by: the parameter's value p and the relative
/// sensitivity of the weakest eigenvalue, e = (p / lambda_1) d lambda_1 / dp = d ln lambda_1 / d ln p,
/// unit-free (a 1 % increase of p changes lambda_1 by about e %), so parameters of different units
/// (1/m against N/m against Nm/rad) compare.
struct RankedSensitivity {
    int index = 0;         ///< into Analysis::sensitivities
    double value = 0.0;    ///< p
    double relative = 0.0; ///< e; NaN when lambda_1 = 0 (no relative change of a zero)
};

/// The field of the grasp a sensitivity belongs to: `double&` of a Grasp, `const double&` of a
/// const one (a coupling is one entry; its mirror is not moved). Throws std::out_of_range for a
/// part the grasp does not have.
template <class G> auto& parameterField(G& grasp, const Sensitivity& s)
{
    if (s.kind == ParameterKind::SynergyStiffness) {
        return grasp.synergies.stiffness.at(static_cast<std::size_t>(s.index));
    }
    auto& f = grasp.fingers.at(static_cast<std::size_t>(s.finger));
    if (s.kind == ParameterKind::JointStiffness) {
        return f.joints.at(static_cast<std::size_t>(s.joint)).stiffness;
    }
    if (s.kind == ParameterKind::JointCoupling) {
        return f.jointStiffness.at(static_cast<std::size_t>(s.joint)).at(static_cast<std::size_t>(s.index));
    }
    if (s.kind == ParameterKind::TendonStiffness) {
        return f.tendons.at(static_cast<std::size_t>(s.index)).stiffness;
    }
    auto& list = s.joint < 0 ? f.baseContacts : f.joints.at(static_cast<std::size_t>(s.joint)).link.contacts;
    auto& c = list.at(static_cast<std::size_t>(s.contact));
    switch (s.kind) {
    case ParameterKind::KappaFinger:
        return c.kappaFinger;
    case ParameterKind::SurfaceStiffnessX:
        return c.surfaceStiffness(0, 0);
    case ParameterKind::SurfaceStiffnessY:
        return c.surfaceStiffness(1, 1);
    case ParameterKind::SurfaceStiffnessZeta:
        return c.surfaceStiffness(2, 2);
    default:
        return c.kappaObject;
    }
}

/// The value p of the parameter a sensitivity belongs to.
double parameterValue(const Sensitivity& s, const Grasp& grasp);

/// Every sensitivity of the analysis, largest |e| first; those without e (lambda_1 = 0) last, by
/// |d lambda_1 / dp|. Ties keep the analysis's order.
std::vector<RankedSensitivity> rankSensitivities(const Analysis& analysis, const Grasp& grasp);

/// The parameter in words, e.g. "right, link 2: κ_o", "left, link 1, contact 2: surface stiffness ζ",
/// "palm, base: κ_f", "finger 3, joint 1: stiffness" (fingers by name, else by number; a contact
/// number only where its link has more than one; numbers from 1). The path is parameterPath.
std::string parameterLabel(const Sensitivity& s, const Grasp& grasp);

/// Any parameter path (ParameterPath.h) in the same words: "object: x", "outline: radius",
/// "right, base: y", "right, joint 1: q0", "left, link 2: normal force", "gravity: y". The path
/// itself when it names nothing of the grasp. parameterLabel(s, g) is that of parameterPath(s).
std::string parameterPathLabel(std::string_view path, const Grasp& grasp);

} // namespace prehensile
