#include "commands/AddFingerCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

AddFingerCommand::AddFingerCommand(GraspDocument* document, int index, const Finger& finger)
    : DocumentCommand(document, 0, QObject::tr("Add finger")), index_(index), finger_(finger)
{
}

void AddFingerCommand::redo()
{
    document_->insertFinger(index_, finger_);
    document_->setSelection(GraspRef::fingerRef(index_));
}

void AddFingerCommand::undoChange()
{
    document_->removeFinger(index_);
}

} // namespace prehensile::widgets
