#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Removes a finger (it keeps a copy for undo).
class RemoveFingerCommand : public DocumentCommand {
public:
    RemoveFingerCommand(GraspDocument* document, int index, const Finger& finger);

    void redo() override;

protected:
    void undoChange() override;

private:
    int index_;
    Finger finger_;
};

} // namespace prehensile::widgets
