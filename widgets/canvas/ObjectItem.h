#pragma once

#include "canvas/CanvasState.h"
#include "geometry/OutlineHandles.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <QPainterPath>

class QPainter;

namespace prehensile::widgets {

/// A thin mirror of the grasped object: its outline (when the file has one) with the handles
/// that resize or reshape it, and its reference frame, the frame eps_o and H^fs are expressed in.
class ObjectItem {
public:
    void syncWithModel(const Grasp& grasp);
    void paintOutline(QPainter& painter, const CanvasState& state) const;
    void paintFrame(QPainter& painter, const CanvasState& state) const;
    void paintHandles(QPainter& painter, const CanvasState& state) const;

    Eigen::Vector2d origin() const { return origin_; }
    bool hasOutline() const { return !outline_.isEmpty(); }
    /// The outline in model coordinates (m).
    const QPainterPath& outline() const { return outline_; }
    /// The outline's handles (base frame), in the order of outlineHandles().
    const std::vector<OutlineHandle>& handles() const { return handles_; }
    static constexpr double handleRadius = 6.0;        ///< px
    static constexpr double outlineHandleRadius = 4.0; ///< px
    static constexpr double axisLength = 34.0;         ///< px

private:
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    double theta_ = 0.0;
    QPainterPath outline_;
    std::vector<OutlineHandle> handles_;
};

} // namespace prehensile::widgets
