#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Changes the length of a link.
class ResizeLinkCommand : public DocumentCommand {
public:
    ResizeLinkCommand(GraspDocument* document, int finger, int joint, double before, double after, int serial = 0);

    int id() const override { return static_cast<int>(CommandId::ResizeLink); }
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
