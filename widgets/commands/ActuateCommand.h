#pragma once

#include "commands/ReplaceGraspCommand.h"

#include <QString>
#include <memory>

namespace prehensile::widgets {

/// "Actuate": the actuated fingers close as their tendons pull against the return springs, the
/// contacts are made where the links touch and the other forces balanced (collision/Actuate.h),
/// as one undoable edit.
class ActuateCommand : public ReplaceGraspCommand {
public:
    /// The command, or null with the reasons in `why` (one per line: no finger actuated, a finger
    /// that cannot reach, links that collide) or when the hand is actuated already. `summary` gets
    /// what each joint did, "; " between joints, and the ejection in words when the object is
    /// ejected (the command is still made: it is the grasp the hand reaches).
    static std::unique_ptr<ActuateCommand> create(GraspDocument* document, QString* why, QString* summary);

private:
    ActuateCommand(GraspDocument* document, const Grasp& before, const Grasp& after);
};

} // namespace prehensile::widgets
