#pragma once

#include "collision/CloseHand.h"

#include <string>

namespace prehensile {

/// What Close Hand did, as `prehensile-cli close --format json` writes it (docs/cli.md): closed
/// (ok), problems, created_contacts and joints, each with its path, finger, joint, unit ("rad" or
/// "m"), from, to, touched, stop {cause, touching, against, gap (m; null when no link has a
/// body), nearest} (each part {path, part, contact}; null when none) and explanation. `closed` is
/// the grasp the hand reached (for the joints' types), or the input when there is none.
std::string closeHandToJson(const CloseHandResult& result, const Grasp& closed);

} // namespace prehensile
