#include "commands/RenameFingerCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

RenameFingerCommand::RenameFingerCommand(GraspDocument* document, int finger, const std::string& before,
                                         const std::string& after, int serial)
    : DocumentCommand(document, serial, QObject::tr("Rename finger")), finger_(finger), before_(before), after_(after)
{
}

bool RenameFingerCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    const auto* o = static_cast<const RenameFingerCommand*>(other);
    if (!(o->finger_ == finger_)) {
        return false;
    }
    after_ = o->after_;
    return true;
}

void RenameFingerCommand::redo()
{
    document_->setFingerName(finger_, after_);
}

void RenameFingerCommand::undoChange()
{
    document_->setFingerName(finger_, before_);
}

} // namespace prehensile::widgets
