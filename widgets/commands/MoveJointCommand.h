#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Turns a revolute joint or slides a prismatic one: sets q0.
class MoveJointCommand : public DocumentCommand {
public:
    MoveJointCommand(GraspDocument* document, int finger, int joint, double before, double after, int serial = 0);

    int id() const override { return static_cast<int>(CommandId::MoveJoint); }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;

protected:
    void undoChange() override;

private:
    int finger_;
    int joint_;
    double before_;
    double after_;
};

} // namespace prehensile::widgets
