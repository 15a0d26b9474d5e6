#pragma once

#include "commands/DocumentCommand.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Replaces the whole grasp with one the core computed (balanced forces, a snapped contact, a
/// scaled internal force) and puts the old one back on undo, so undo restores it exactly.
class ReplaceGraspCommand : public DocumentCommand {
public:
    ReplaceGraspCommand(GraspDocument* document, const QString& text, const Grasp& before, const Grasp& after);

    void redo() override;
    const Grasp& before() const { return before_; }
    const Grasp& after() const { return after_; }

protected:
    void undoChange() override;

private:
    Grasp before_;
    Grasp after_;
};

} // namespace prehensile::widgets
