#pragma once

#include "mechanics/Analysis.h"
#include "mechanics/SensitivityRanking.h"
#include "model/Grasp.h"

namespace prehensile::test {

/// The grasp field a sensitivity is taken with respect to (a coupling: one entry; a test moves its
/// mirror too, movePairedEntry).
inline double& parameterRef(Grasp& g, const Sensitivity& s)
{
    return parameterField(g, s);
}

} // namespace prehensile::test
