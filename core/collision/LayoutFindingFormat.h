#pragma once

#include "collision/LayoutFinding.h"

#include <string>
#include <vector>

namespace prehensile {

/// One line per finding ("error: <message>"), then a count line ("2 errors, 1 warning, 0 info").
std::string layoutFindingsToText(const std::vector<LayoutFinding>& findings);

/// {"errors": n, "warnings": n, "infos": n, "findings": [{"severity", "kind", "parts": [{"kind",
/// "path", "finger", "joint", "contact"}], "place": [x, y] (m, base frame), "value", "unit",
/// "message"}]}, two-space indent, final newline.
std::string layoutFindingsToJson(const std::vector<LayoutFinding>& findings);

/// Unit of a finding's value: "m", "rad", "1/m" or "" (checks skipped); a joint-limit finding
/// carries its own (rad for a revolute joint, m for a prismatic one) in LayoutFinding::unit.
const char* findingValueUnit(FindingKind kind);

} // namespace prehensile
