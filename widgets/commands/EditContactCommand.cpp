#include "commands/EditContactCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

EditContactCommand::EditContactCommand(GraspDocument* document, const GraspRef& contact, const Contact& before,
                                       const Contact& after, int serial)
    : DocumentCommand(document, serial, QObject::tr("Edit contact")), contact_(contact), before_(before), after_(after)
{
}

bool EditContactCommand::mergeWith(const QUndoCommand* other)
{
    if (!sameGesture(other)) {
        return false;
    }
    const auto* o = static_cast<const EditContactCommand*>(other);
    if (!(o->contact_ == contact_)) {
        return false;
    }
    after_ = o->after_;
    return true;
}

void EditContactCommand::redo()
{
    document_->setContact(contact_, after_);
}

void EditContactCommand::undoChange()
{
    document_->setContact(contact_, before_);
}

} // namespace prehensile::widgets
