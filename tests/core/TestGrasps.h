#pragma once

#include "model/Grasp.h"
#include "model/PaperExample.h"

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>

namespace prehensile::test {

/// The Section 6 example (its one definition, model/PaperExample), with its stadium outline.
inline Grasp paperExample()
{
    return prehensile::paperExample();
}

} // namespace prehensile::test
