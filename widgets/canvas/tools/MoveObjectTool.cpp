#include "canvas/tools/MoveObjectTool.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"

namespace prehensile::widgets {

MoveObjectTool::MoveObjectTool(GraspDocument* document, const CanvasMouse& press)
    : DragTool(document, press), start_(document->grasp().objectPose)
{
}

std::unique_ptr<DocumentCommand> MoveObjectTool::commandFor(const CanvasMouse& mouse)
{
    const Eigen::Vector2d d = mouse.model - press_.model;
    const Pose2 after{start_.x + d.x(), start_.y + d.y(), start_.theta};
    return moveObjectCommand(document_, start_, after, serial_);
}

bool MoveObjectTool::changedFromStart() const
{
    return !(document_->grasp().objectPose == start_);
}

} // namespace prehensile::widgets
