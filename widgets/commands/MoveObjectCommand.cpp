#include "commands/MoveObjectCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

MoveObjectCommand::MoveObjectCommand(GraspDocument* document, const Pose2& before, const Pose2& after, int serial)
    : DocumentCommand(document, serial, QObject::tr("Move object frame")), before_(before), after_(after)
{
}

bool MoveObjectCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    after_ = static_cast<const MoveObjectCommand*>(other)->after_;
    mergeKeptFingers(*static_cast<const DocumentCommand*>(other));
    return true;
}

void MoveObjectCommand::redo()
{
    redoKeepingClosed([this] { document_->setObjectPose(after_); });
}

void MoveObjectCommand::undoChange()
{
    undoKeepingClosed([this] { document_->setObjectPose(before_); });
}

} // namespace prehensile::widgets
