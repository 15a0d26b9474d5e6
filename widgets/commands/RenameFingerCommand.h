#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Renames a finger.
class RenameFingerCommand : public DocumentCommand {
public:
    RenameFingerCommand(GraspDocument* document, int finger, const std::string& before, const std::string& after,
                        int serial = 0);

    int id() const override { return static_cast<int>(CommandId::RenameFinger); }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;

protected:
    void undoChange() override;

private:
    int finger_;
    std::string before_;
    std::string after_;
};

} // namespace prehensile::widgets
