#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"
#include "model/JointCouplingSlice.h"

namespace prehensile::widgets {

/// Removes a joint and its link from a finger.
class RemoveJointCommand : public DocumentCommand {
public:
    RemoveJointCommand(GraspDocument* document, int finger, int index, const Joint& joint);

    void redo() override;

protected:
    void undoChange() override;

private:
    int finger_;
    int index_;
    Joint joint_;
    JointCouplingSlice coupling_; ///< its row of joint_stiffness and its tendon radii, put back on undo
};

} // namespace prehensile::widgets
