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
    /// The loads: the centre of mass (the quartered disc) with the weight as an arrow from it along
    /// gravity, and the external force at the object origin (dashed) with its moment, on the
    /// contact forces' scale (m per N; 0: a fixed length).
    void paintLoads(QPainter& painter, const CanvasState& state, double metresPerNewton) const;
    /// The loads only: cheap, done on every change (the outline is synced when the frame moves).
    void syncLoads(const Grasp& grasp);

    Eigen::Vector2d origin() const { return origin_; }
    bool hasWeight() const { return weight_ != Eigen::Vector2d::Zero(); }
    Eigen::Vector2d centreOfMass() const { return centreOfMass_; }   ///< base frame, m
    Eigen::Vector2d weight() const { return weight_; }               ///< base frame, N
    Eigen::Vector2d externalForce() const { return externalForce_; } ///< base frame, N
    static constexpr double massHandleRadius = 7.0;                  ///< px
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
    Eigen::Vector2d centreOfMass_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d weight_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d externalForce_ = Eigen::Vector2d::Zero();
    double externalMoment_ = 0.0;
    double mass_ = 0.0;
};

} // namespace prehensile::widgets
