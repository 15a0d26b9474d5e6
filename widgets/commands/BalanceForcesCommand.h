#pragma once

#include "commands/ReplaceGraspCommand.h"

#include <QString>
#include <memory>

namespace prehensile::widgets {

/// "Balance forces": the normal forces closest to the user's that give G^fs = 0 with every force at
/// least a minimum (balanceForces), as one undoable edit.
class BalanceForcesCommand : public ReplaceGraspCommand {
public:
    /// The command, or null with the reason in `why` when no balanced forces exist (or the forces
    /// are already balanced).
    static std::unique_ptr<BalanceForcesCommand> create(GraspDocument* document, double minimumForce, QString* why);

private:
    BalanceForcesCommand(GraspDocument* document, const Grasp& before, const Grasp& after);
};

} // namespace prehensile::widgets
