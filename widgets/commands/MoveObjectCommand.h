#pragma once

#include "commands/DocumentCommand.h"
#include "model/Pose2.h"

namespace prehensile::widgets {

/// Moves the object reference frame (the frame eps_o and H^fs are expressed in).
class MoveObjectCommand : public DocumentCommand {
public:
    MoveObjectCommand(GraspDocument* document, const Pose2& before, const Pose2& after, int serial = 0);

    int id() const override { return static_cast<int>(CommandId::MoveObject); }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;

protected:
    void undoChange() override;

private:
    Pose2 before_;
    Pose2 after_;
};

} // namespace prehensile::widgets
