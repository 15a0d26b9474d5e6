#include "canvas/tools/DragTool.h"

#include "commands/DocumentCommand.h"
#include "document/GraspDocument.h"

#include <QUndoStack>
#include <cmath>

namespace prehensile::widgets {

DragTool::DragTool(GraspDocument* document, const CanvasMouse& press)
    : document_(document), press_(press), serial_(document->nextGestureSerial())
{
}

void DragTool::move(const CanvasMouse& mouse)
{
    constexpr double threshold = 3.0; // px
    if (!dragging_) {
        const QPointF d = mouse.px - press_.px;
        if (std::hypot(d.x(), d.y()) < threshold) {
            return;
        }
        dragging_ = true;
    }
    std::unique_ptr<DocumentCommand> command = commandFor(mouse);
    if (!command) {
        return;
    }
    DocumentCommand* raw = command.get();
    document_->undoStack()->push(command.release()); // merges into first_ after the first push
    if (first_ == nullptr) {
        first_ = raw;
    }
}

void DragTool::release()
{
    if (first_ != nullptr && !changedFromStart()) {
        cancel(); // dragged back to where it started: no undo step
    }
    first_ = nullptr;
}

void DragTool::cancel()
{
    QUndoStack* stack = document_->undoStack();
    if (first_ != nullptr && stack->index() > 0 && stack->command(stack->index() - 1) == first_) {
        first_->cancel();
        stack->undo();
    }
    first_ = nullptr;
    dragging_ = false;
}

} // namespace prehensile::widgets
