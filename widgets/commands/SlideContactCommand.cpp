#include "commands/SlideContactCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

SlideContactCommand::SlideContactCommand(GraspDocument* document, const GraspRef& contact, double before, double after,
                                         int serial)
    : DocumentCommand(document, serial, QObject::tr("Slide contact")), contact_(contact), before_(before), after_(after)
{
}

bool SlideContactCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    const auto* o = static_cast<const SlideContactCommand*>(other);
    if (!(o->contact_ == contact_)) {
        return false;
    }
    after_ = o->after_;
    return true;
}

void SlideContactCommand::redo()
{
    document_->setContactPosition(contact_, after_);
}

void SlideContactCommand::undoChange()
{
    document_->setContactPosition(contact_, before_);
}

} // namespace prehensile::widgets
