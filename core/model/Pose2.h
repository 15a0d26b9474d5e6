#pragma once

namespace prehensile {

/// A planar pose: position (m) and orientation (rad) of a frame in its parent frame.
struct Pose2 {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;

    friend bool operator==(const Pose2&, const Pose2&) = default;
};

} // namespace prehensile
