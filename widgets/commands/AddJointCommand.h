#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Adds a joint (and its link) to a finger.
class AddJointCommand : public DocumentCommand {
public:
    AddJointCommand(GraspDocument* document, int finger, int index, const Joint& joint);

    void redo() override;

protected:
    void undoChange() override;

private:
    int finger_;
    int index_;
    Joint joint_;
};

} // namespace prehensile::widgets
