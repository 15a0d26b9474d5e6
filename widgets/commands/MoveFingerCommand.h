#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Moves a finger base (a drag merges into one step).
class MoveFingerCommand : public DocumentCommand {
public:
    MoveFingerCommand(GraspDocument* document, int finger, const Pose2& before, const Pose2& after, int serial = 0);

    int id() const override { return static_cast<int>(CommandId::MoveFinger); }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;

protected:
    void undoChange() override;

private:
    int finger_;
    Pose2 before_;
    Pose2 after_;
};

} // namespace prehensile::widgets
