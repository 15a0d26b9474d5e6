#pragma once

#include <string>

namespace prehensile {

struct FullLoadMargin;
struct LoadMargin;

/// The full model's load margin as JSON (docs/cli.md, `nonlinear_margin`): available, why, model,
/// relative_tolerance, force_limit, moment_limit, weakest_force, moment_counter_clockwise,
/// moment_clockwise, directions and, with withCurve, curve. Each direction: angle (forces only),
/// margin (null when nothing ends it up to the limit), ends_at, end, contact, linear_margin.
std::string fullMarginToJson(const FullLoadMargin& margin, const LoadMargin& linear, int indent = 2,
                             bool withCurve = true);

/// One line for people: "load margin (full model): weakest force 0.61 N towards 221 deg (base
/// frame), loses stable equilibrium; linear model 2.37 N; moments ...". Numbers to three digits.
std::string fullMarginText(const FullLoadMargin& margin, const LoadMargin& linear);

} // namespace prehensile
