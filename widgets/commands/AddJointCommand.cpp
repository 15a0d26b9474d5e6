#include "commands/AddJointCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

AddJointCommand::AddJointCommand(GraspDocument* document, int finger, int index, const Joint& joint)
    : DocumentCommand(document, 0, QObject::tr("Add joint")), finger_(finger), index_(index), joint_(joint)
{
}

void AddJointCommand::redo()
{
    document_->insertJoint(finger_, index_, joint_);
    document_->setSelection(GraspRef::jointRef(finger_, index_));
}

void AddJointCommand::undoChange()
{
    document_->removeJoint(finger_, index_);
}

} // namespace prehensile::widgets
