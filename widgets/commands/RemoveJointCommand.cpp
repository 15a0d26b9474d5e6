#include "commands/RemoveJointCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

RemoveJointCommand::RemoveJointCommand(GraspDocument* document, int finger, int index, const Joint& joint)
    : DocumentCommand(document, 0, QObject::tr("Remove joint")), finger_(finger), index_(index), joint_(joint)
{
}

void RemoveJointCommand::redo()
{
    document_->removeJoint(finger_, index_, &coupling_);
}

void RemoveJointCommand::undoChange()
{
    document_->insertJoint(finger_, index_, joint_, &coupling_);
    document_->setSelection(GraspRef::jointRef(finger_, index_));
}

} // namespace prehensile::widgets
