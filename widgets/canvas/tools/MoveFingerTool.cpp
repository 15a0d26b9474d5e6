#include "canvas/tools/MoveFingerTool.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"

namespace prehensile::widgets {

MoveFingerTool::MoveFingerTool(GraspDocument* document, const CanvasMouse& press, int finger)
    : DragTool(document, press), finger_(finger), start_(document->grasp().fingers.at(finger).base)
{
}

std::unique_ptr<DocumentCommand> MoveFingerTool::commandFor(const CanvasMouse& mouse)
{
    const Eigen::Vector2d d = mouse.model - press_.model;
    const Pose2 after{start_.x + d.x(), start_.y + d.y(), start_.theta};
    return moveFingerCommand(document_, finger_, start_, after, serial_);
}

bool MoveFingerTool::changedFromStart() const
{
    return !(document_->grasp().fingers.at(finger_).base == start_);
}

} // namespace prehensile::widgets
