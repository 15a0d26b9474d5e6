#include "commands/RemoveContactCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

RemoveContactCommand::RemoveContactCommand(GraspDocument* document, const GraspRef& where, const Contact& contact)
    : DocumentCommand(document, 0, QObject::tr("Remove contact")), where_(where), contact_(contact)
{
}

void RemoveContactCommand::redo()
{
    document_->removeContact(where_);
}

void RemoveContactCommand::undoChange()
{
    document_->insertContact(where_, contact_);
    document_->setSelection(where_);
}

} // namespace prehensile::widgets
