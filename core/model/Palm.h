#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace prehensile {

/// The palm: a plate the fingers mount on, in the base frame. The plate is every point within
/// half its thickness of a polyline (its mid-line): open, a bar or a bent plate; closed, a frame
/// round the object. SI units.
struct Palm {
    std::vector<Eigen::Vector2d> points; ///< the mid-line's vertices, base frame, m
    bool closed = false;                 ///< the last point joins the first
    double thickness = 0.0;              ///< m, > 0

    friend bool operator==(const Palm& a, const Palm& b)
    {
        return a.points == b.points && a.closed == b.closed && a.thickness == b.thickness;
    }
};

/// Limits of a palm the model and its file accept.
struct PalmLimits {
    static constexpr std::size_t maxPoints = 64;
    /// A finger base farther than this from the plate is off the palm (a layout warning), m.
    static constexpr double mountTolerance = 1e-4;
};

/// Distance from a point to the plate, m: 0 on or inside it (base frame).
double distanceToPalm(const Palm& palm, const Eigen::Vector2d& point);

} // namespace prehensile
