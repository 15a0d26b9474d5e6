#include "commands/MoveJointCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

MoveJointCommand::MoveJointCommand(GraspDocument* document, int finger, int joint, double before, double after,
                                   int serial)
    : DocumentCommand(document, serial, QObject::tr("Move joint")), finger_(finger), joint_(joint), before_(before),
      after_(after)
{
}

bool MoveJointCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    const auto* o = static_cast<const MoveJointCommand*>(other);
    if (!(o->finger_ == finger_ && o->joint_ == joint_)) {
        return false;
    }
    after_ = o->after_;
    return true;
}

void MoveJointCommand::redo()
{
    document_->setJointValue(finger_, joint_, after_);
}

void MoveJointCommand::undoChange()
{
    document_->setJointValue(finger_, joint_, before_);
}

} // namespace prehensile::widgets
