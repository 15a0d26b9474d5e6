#pragma once

#include "commands/ReplaceGraspCommand.h"

#include <QString>
#include <memory>

namespace prehensile::widgets {

/// Scales the internal (squeezing) part of the contact forces by a factor, leaving G^fs as it is
/// (scaleInternalForce), as one undoable edit.
class ScaleInternalForceCommand : public ReplaceGraspCommand {
public:
    /// The command, or null with the reason in `why`.
    static std::unique_ptr<ScaleInternalForceCommand> create(GraspDocument* document, double factor, QString* why);

private:
    ScaleInternalForceCommand(GraspDocument* document, const Grasp& before, const Grasp& after, double factor);
};

} // namespace prehensile::widgets
