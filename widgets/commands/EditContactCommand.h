#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Sets the parameters of a contact (property panel edits).
class EditContactCommand : public DocumentCommand {
public:
    EditContactCommand(GraspDocument* document, const GraspRef& contact, const Contact& before, const Contact& after,
                       int serial = 0);

    int id() const override { return static_cast<int>(CommandId::EditContact); }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;

protected:
    void undoChange() override;

private:
    GraspRef contact_;
    Contact before_;
    Contact after_;
};

} // namespace prehensile::widgets
