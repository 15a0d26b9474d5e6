#pragma once

#include "quality/GraspHints.h"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace prehensile {

/// The hints as JSON (docs/cli.md, "analyze"): an array of {kind, text, brief} with, where they
/// apply, parameter, value, direction and relative (move-parameter), point (m, object frame) and
/// mode (the displacement x, y, zeta nothing resists).
nlohmann::ordered_json hintsJson(const std::vector<GraspHint>& hints);

/// The hints as lines for people, "hint: ..." each; empty without hints.
std::string hintsText(const std::vector<GraspHint>& hints);

} // namespace prehensile
