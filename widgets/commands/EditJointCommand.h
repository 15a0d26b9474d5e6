#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Sets the parameters of a joint and its link (property panel edits).
class EditJointCommand : public DocumentCommand {
public:
    EditJointCommand(GraspDocument* document, int finger, int joint, const Joint& before, const Joint& after,
                     int serial = 0);

    int id() const override { return static_cast<int>(CommandId::EditJoint); }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;

protected:
    void undoChange() override;

private:
    int finger_;
    int joint_;
    Joint before_;
    Joint after_;
};

} // namespace prehensile::widgets
