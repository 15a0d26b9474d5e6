#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Slides a contact along its link surface.
class SlideContactCommand : public DocumentCommand {
public:
    SlideContactCommand(GraspDocument* document, const GraspRef& contact, double before, double after, int serial = 0);

    int id() const override { return static_cast<int>(CommandId::SlideContact); }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;

protected:
    void undoChange() override;

private:
    GraspRef contact_;
    double before_;
    double after_;
};

} // namespace prehensile::widgets
