#include "commands/EditJointCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

EditJointCommand::EditJointCommand(GraspDocument* document, int finger, int joint, const Joint& before,
                                   const Joint& after, int serial)
    : DocumentCommand(document, serial, QObject::tr("Edit joint")), finger_(finger), joint_(joint), before_(before),
      after_(after)
{
}

bool EditJointCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    const auto* o = static_cast<const EditJointCommand*>(other);
    if (!(o->finger_ == finger_ && o->joint_ == joint_)) {
        return false;
    }
    after_ = o->after_;
    mergeKeptFingers(*o);
    return true;
}

void EditJointCommand::redo()
{
    // A new link length moves what the fingers rest on; a new q0 is the user's own posture.
    if (before_.link.length != after_.link.length) {
        redoKeepingClosed([this] { document_->setJoint(finger_, joint_, after_); });
    } else {
        document_->setJoint(finger_, joint_, after_);
    }
}

void EditJointCommand::undoChange()
{
    undoKeepingClosed([this] { document_->setJoint(finger_, joint_, before_); });
}

} // namespace prehensile::widgets
