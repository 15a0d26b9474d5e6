#pragma once

// The top-level "synergies" key (version 9): {"matrix": [[...], ...], "stiffness": [k_z or "rigid"]}.

#include "io/JsonDocument.h"
#include "model/Synergies.h"

namespace prehensile {

/// Reads the key's value; throws FieldError naming the field for a value of the wrong type. The
/// shape, the rank and the stiffnesses' signs are validateSynergies' (model/Synergies.h).
Synergies readSynergies(const Json& value);

/// The key's value; a rigid synergy's stiffness is written "rigid".
Json synergiesJson(const Synergies& synergies);

} // namespace prehensile
