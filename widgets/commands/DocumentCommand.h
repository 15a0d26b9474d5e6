#pragma once

#include "model/Finger.h"

#include <QUndoCommand>
#include <functional>
#include <optional>
#include <vector>

namespace prehensile::widgets {

class GraspDocument;

/// Ids of the commands that merge: a drag or a slider drag pushes one command per move with
/// the same gesture serial, and they merge into one undo step.
enum class CommandId {
    MoveFinger = 1,
    MoveJoint,
    ResizeLink,
    SlideContact,
    MoveObject,
    EditContact,
    EditJoint,
    RenameFinger,
    EditObjectShape,
    EditLoad,
};

/// Base of the editor's undo commands: the document they act on, the gesture serial they merge
/// by (0: never merge) and cancel(), which makes the next undo drop the command (Esc in a drag).
class DocumentCommand : public QUndoCommand {
public:
    DocumentCommand(GraspDocument* document, int serial, const QString& text)
        : QUndoCommand(text), document_(document), serial_(serial)
    {
    }

    int serial() const { return serial_; }
    void cancel() { cancelled_ = true; }

    void undo() final
    {
        undoChange();
        if (cancelled_) {
            setObsolete(true);
        }
    }

protected:
    virtual void undoChange() = 0;

    /// For the commands that move what the fingers rest on (the object frame, a finger base, a
    /// link length, the outline): with "Keep fingers on the object" on, redo applies `change` and
    /// then re-places the fingers (keepFingersClosed) as part of the same command; the fingers
    /// before and after are kept, so undo and redo restore them exactly.
    void redoKeepingClosed(const std::function<void()>& change);
    /// Undoes `change` and puts the fingers back as they were before the command.
    void undoKeepingClosed(const std::function<void()>& change);
    /// In mergeWith: the fingers after are those after the merged command (the document's now).
    void mergeKeptFingers(const DocumentCommand& other);

    /// True when `other` continues the same gesture as this command.
    bool sameGesture(const QUndoCommand* other) const
    {
        const auto* o = dynamic_cast<const DocumentCommand*>(other);
        return o != nullptr && o->id() == id() && serial_ != 0 && o->serial_ == serial_;
    }

    GraspDocument* document_;

private:
    int serial_;
    bool cancelled_ = false;
    std::optional<std::vector<Finger>> fingersBefore_;
    std::optional<std::vector<Finger>> fingersAfter_;
};

} // namespace prehensile::widgets
