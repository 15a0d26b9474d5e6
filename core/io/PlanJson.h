#pragma once

#include "design/GraspPlanner.h"

#include <nlohmann/json.hpp>

namespace prehensile {

/// The report of a plan (docs/cli.md, "plan"): the objective, rho, whether a stable valid grasp
/// was found and the message, the ranking, and every candidate with its pose (m, m, rad), squeeze
/// (N), verdict, objective, unit-free lambda_min and what it breaks. Numbers that are not finite
/// are null (an eigenvalue immobilised at first order is the string "inf").
nlohmann::ordered_json planReport(const PlanResult& result);

} // namespace prehensile
