#pragma once

#include "commands/ReplaceGraspCommand.h"
#include "document/GraspRef.h"

#include <QString>
#include <memory>

namespace prehensile::widgets {

/// "Snap contact to outline": places a contact where its link surface touches the object outline
/// with normals that agree (snapContactToOutline), as one undoable edit.
class SnapContactCommand : public ReplaceGraspCommand {
public:
    /// The command, or null with the reason in `why` (no outline, no placement touches, already
    /// in place).
    static std::unique_ptr<SnapContactCommand> create(GraspDocument* document, const GraspRef& contact, QString* why);

private:
    SnapContactCommand(GraspDocument* document, const Grasp& before, const Grasp& after);
};

} // namespace prehensile::widgets
