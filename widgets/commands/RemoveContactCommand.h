#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Removes a contact.
class RemoveContactCommand : public DocumentCommand {
public:
    RemoveContactCommand(GraspDocument* document, const GraspRef& where, const Contact& contact);

    void redo() override;

protected:
    void undoChange() override;

private:
    GraspRef where_;
    Contact contact_;
};

} // namespace prehensile::widgets
