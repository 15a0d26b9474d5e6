#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Adds a contact to a link or the palm at where.contact.
class AddContactCommand : public DocumentCommand {
public:
    AddContactCommand(GraspDocument* document, const GraspRef& where, const Contact& contact);

    void redo() override;

protected:
    void undoChange() override;

private:
    GraspRef where_;
    Contact contact_;
};

} // namespace prehensile::widgets
