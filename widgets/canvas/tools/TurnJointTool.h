#pragma once

#include "canvas/tools/DragTool.h"

namespace prehensile::widgets {

/// Drags a link: turns its revolute joint about the joint axis so the link follows the angle
/// of the mouse, or slides its prismatic joint along the rail by the mouse's travel along it.
/// The rest of the chain follows.
class TurnJointTool : public DragTool {
public:
    TurnJointTool(GraspDocument* document, const CanvasMouse& press, int finger, int joint,
                  const Eigen::Vector2d& pivot, const Eigen::Vector2d& axis);
    QCursor cursor() const override;

protected:
    std::unique_ptr<DocumentCommand> commandFor(const CanvasMouse& mouse) override;
    bool changedFromStart() const override;

private:
    int finger_;
    int joint_;
    bool revolute_;
    Eigen::Vector2d pivot_;
    Eigen::Vector2d axis_;
    double start_;
    double lastAngle_;
    double turned_ = 0.0; ///< accumulated turn, rad (may exceed a full turn)
};

} // namespace prehensile::widgets
