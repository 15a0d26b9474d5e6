#pragma once

#include "canvas/tools/CanvasMouse.h"

#include <QCursor>
#include <memory>

namespace prehensile::widgets {

class DocumentCommand;
class GraspDocument;

/// One drag gesture on the canvas, a small state machine: pressed -> dragging -> released or
/// cancelled. Each move pushes a command with the gesture's serial, so the whole drag merges into
/// one undo step; cancel() (Esc) undoes it and drops it from the history. Moves under a few
/// pixels from the press do nothing, so a click only selects.
class DragTool {
public:
    DragTool(GraspDocument* document, const CanvasMouse& press);
    virtual ~DragTool() = default;

    void move(const CanvasMouse& mouse);
    void release();
    void cancel();
    virtual QCursor cursor() const = 0;

protected:
    /// Pushes the command for the mouse at `mouse`, or returns nullptr when there is nothing to do.
    virtual std::unique_ptr<DocumentCommand> commandFor(const CanvasMouse& mouse) = 0;
    /// True when the document differs from the state at the press.
    virtual bool changedFromStart() const = 0;

    GraspDocument* document_;
    CanvasMouse press_;
    int serial_;

private:
    DocumentCommand* first_ = nullptr;
    bool dragging_ = false;
};

} // namespace prehensile::widgets
