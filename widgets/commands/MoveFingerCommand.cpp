#include "commands/MoveFingerCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

MoveFingerCommand::MoveFingerCommand(GraspDocument* document, int finger, const Pose2& before, const Pose2& after,
                                     int serial)
    : DocumentCommand(document, serial, QObject::tr("Move finger")), finger_(finger), before_(before), after_(after)
{
}

bool MoveFingerCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    const auto* o = static_cast<const MoveFingerCommand*>(other);
    if (!(o->finger_ == finger_)) {
        return false;
    }
    after_ = o->after_;
    mergeKeptFingers(*static_cast<const DocumentCommand*>(other));
    return true;
}

void MoveFingerCommand::redo()
{
    redoKeepingClosed([this] { document_->setFingerBase(finger_, after_); });
}

void MoveFingerCommand::undoChange()
{
    undoKeepingClosed([this] { document_->setFingerBase(finger_, before_); });
}

} // namespace prehensile::widgets
