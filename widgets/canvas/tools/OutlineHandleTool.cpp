#include "canvas/tools/OutlineHandleTool.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "geometry/OutlineHandles.h"

namespace prehensile::widgets {

OutlineHandleTool::OutlineHandleTool(GraspDocument* document, const CanvasMouse& press, int handle)
    : DragTool(document, press), handle_(handle), start_(document->grasp().objectShape)
{
    const std::vector<OutlineHandle> handles = outlineHandles(start_, document->grasp().objectPose);
    if (handle >= 0 && handle < static_cast<int>(handles.size())) {
        startPoint_ = handles[static_cast<std::size_t>(handle)].point;
    }
}

std::unique_ptr<DocumentCommand> OutlineHandleTool::commandFor(const CanvasMouse& mouse)
{
    // The handle keeps its offset from the mouse, so a press beside it does not make it jump.
    const Eigen::Vector2d target = startPoint_ + (mouse.model - press_.model);
    const std::optional<ObjectShape> moved = moveOutlineHandle(start_, document_->grasp().objectPose, handle_, target);
    if (!moved) {
        return nullptr;
    }
    return editObjectShapeCommand(document_, start_, *moved, serial_);
}

bool OutlineHandleTool::changedFromStart() const
{
    return !(document_->grasp().objectShape == start_);
}

} // namespace prehensile::widgets
