#pragma once

#include "commands/ReplaceGraspCommand.h"

#include <QString>
#include <memory>

namespace prehensile::widgets {

/// "Close hand": every finger closes onto the object outline, the contacts are placed where the
/// pads touch and the forces balanced to the squeeze (closeHand), as one undoable edit.
class CloseHandCommand : public ReplaceGraspCommand {
public:
    /// The command, or null with the reasons in `why` (one per line: a finger that cannot reach,
    /// links that would collide, a pad that does not touch) or when the hand is closed already.
    /// squeeze 0 keeps the grasp's total normal force. `why` ends with what stopped each joint,
    /// one a line; `explanation`, when given, gets the same in one line ("; " between joints).
    static std::unique_ptr<CloseHandCommand> create(GraspDocument* document, double squeeze, QString* why,
                                                    QString* explanation = nullptr);

private:
    CloseHandCommand(GraspDocument* document, const Grasp& before, const Grasp& after);
};

} // namespace prehensile::widgets
