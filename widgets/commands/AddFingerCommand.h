#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Adds a finger at an index.
class AddFingerCommand : public DocumentCommand {
public:
    AddFingerCommand(GraspDocument* document, int index, const Finger& finger);

    void redo() override;

protected:
    void undoChange() override;

private:
    int index_;
    Finger finger_;
};

} // namespace prehensile::widgets
