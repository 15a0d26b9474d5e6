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
    QUndoStack* stack = document_->undoStack();
    stack->push(command.release()); // merges into the gesture's command after the first push
    // The gesture's command is the stack's current one, unless it ended where it began: then it
    // was obsolete and the stack dropped it (a later move pushes a new one).
    const auto* current =
        stack->index() > 0 ? dynamic_cast<const DocumentCommand*>(stack->command(stack->index() - 1)) : nullptr;
    first_ = current != nullptr && current->serial() == serial_ ? const_cast<DocumentCommand*>(current) : nullptr;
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
