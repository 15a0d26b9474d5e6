#pragma once

#include "model/Pose2.h"

#include <numbers>

namespace prehensile::planner_grid {

/// The box of the planner's brute-force grid (tests/tools/PlannerGrid.cpp) and of the planner
/// test that answers to it, as offsets from the project's object pose: x and y from -half to
/// +half (both ends on the grid), theta over a half turn from -90 deg (a stadium repeats itself
/// after a half turn), at the project's own squeeze.
struct Box {
    double halfX = 0.005; ///< m
    double halfY = 0.005; ///< m
    double squeeze = 8.0; ///< N: the paper example's 4 x 2 N
    int nx = 100;
    int ny = 100;
    int ntheta = 36;

    double thetaStep(int nt) const { return std::numbers::pi / nt; }

    Pose2 pose(const Pose2& centre, int ix, int iy, int it, int nx_, int ny_, int nt) const
    {
        return {centre.x - halfX + 2.0 * halfX * ix / (nx_ - 1), centre.y - halfY + 2.0 * halfY * iy / (ny_ - 1),
                centre.theta - 0.5 * std::numbers::pi + it * thetaStep(nt)};
    }
};

} // namespace prehensile::planner_grid
