#include "canvas/tools/ResizeLinkTool.h"

#include "canvas/tools/CanvasCursors.h"
#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"

#include <algorithm>

namespace prehensile::widgets {

ResizeLinkTool::ResizeLinkTool(GraspDocument* document, const CanvasMouse& press, int finger, int joint,
                               const Eigen::Vector2d& axis)
    : DragTool(document, press), finger_(finger), joint_(joint), axis_(axis),
      start_(document->grasp().fingers.at(finger).joints.at(joint).link.length)
{
}

QCursor ResizeLinkTool::cursor() const
{
    return CanvasCursors::along(axis_);
}

std::unique_ptr<DocumentCommand> ResizeLinkTool::commandFor(const CanvasMouse& mouse)
{
    constexpr double shortest = 0.0005;
    const double after = std::max(shortest, start_ + (mouse.model - press_.model).dot(axis_));
    return resizeLinkCommand(document_, finger_, joint_, start_, after, serial_);
}

bool ResizeLinkTool::changedFromStart() const
{
    return document_->grasp().fingers.at(finger_).joints.at(joint_).link.length != start_;
}

} // namespace prehensile::widgets
