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
