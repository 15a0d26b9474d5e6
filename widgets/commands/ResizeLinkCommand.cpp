#include "commands/ResizeLinkCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

ResizeLinkCommand::ResizeLinkCommand(GraspDocument* document, int finger, int joint, double before, double after,
                                     int serial)
    : DocumentCommand(document, serial, QObject::tr("Change link length")), finger_(finger), joint_(joint),
      before_(before), after_(after)
{
}

bool ResizeLinkCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    const auto* o = static_cast<const ResizeLinkCommand*>(other);
    if (!(o->finger_ == finger_ && o->joint_ == joint_)) {
        return false;
    }
    after_ = o->after_;
    mergeKeptFingers(*static_cast<const DocumentCommand*>(other));
    return true;
}

void ResizeLinkCommand::redo()
{
    redoKeepingClosed([this] { document_->setLinkLength(finger_, joint_, after_); });
}

void ResizeLinkCommand::undoChange()
{
    undoKeepingClosed([this] { document_->setLinkLength(finger_, joint_, before_); });
}

} // namespace prehensile::widgets
