#include "commands/EditObjectShapeCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

EditObjectShapeCommand::EditObjectShapeCommand(GraspDocument* document, const ObjectShape& before,
                                               const ObjectShape& after, int serial, const QString& text)
    : DocumentCommand(document, serial, text.isEmpty() ? QObject::tr("Edit object outline") : text), before_(before),
      after_(after)
{
}

bool EditObjectShapeCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    after_ = static_cast<const EditObjectShapeCommand*>(other)->after_;
    mergeKeptFingers(*static_cast<const DocumentCommand*>(other));
    return true;
}

void EditObjectShapeCommand::redo()
{
    redoKeepingClosed([this] { document_->setObjectShape(after_); });
}

void EditObjectShapeCommand::undoChange()
{
    undoKeepingClosed([this] { document_->setObjectShape(before_); });
}

} // namespace prehensile::widgets
