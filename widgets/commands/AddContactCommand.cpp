#include "commands/AddContactCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

AddContactCommand::AddContactCommand(GraspDocument* document, const GraspRef& where, const Contact& contact)
    : DocumentCommand(document, 0, QObject::tr("Add contact")), where_(where), contact_(contact)
{
}

void AddContactCommand::redo()
{
    document_->insertContact(where_, contact_);
    document_->setSelection(where_);
}

void AddContactCommand::undoChange()
{
    document_->removeContact(where_);
}

} // namespace prehensile::widgets
