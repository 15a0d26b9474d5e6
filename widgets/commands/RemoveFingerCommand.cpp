#include "commands/RemoveFingerCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

RemoveFingerCommand::RemoveFingerCommand(GraspDocument* document, int index, const Finger& finger)
    : DocumentCommand(document, 0, QObject::tr("Remove finger")), index_(index), finger_(finger)
{
}

void RemoveFingerCommand::redo()
{
    document_->removeFinger(index_);
}

void RemoveFingerCommand::undoChange()
{
    document_->insertFinger(index_, finger_);
    document_->setSelection(GraspRef::fingerRef(index_));
}

} // namespace prehensile::widgets
