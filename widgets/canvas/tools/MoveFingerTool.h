#pragma once

#include "canvas/tools/DragTool.h"
#include "model/Pose2.h"

namespace prehensile::widgets {

/// Drags a finger base: the whole finger translates with the mouse.
class MoveFingerTool : public DragTool {
public:
    MoveFingerTool(GraspDocument* document, const CanvasMouse& press, int finger);
    QCursor cursor() const override { return Qt::SizeAllCursor; }

protected:
    std::unique_ptr<DocumentCommand> commandFor(const CanvasMouse& mouse) override;
    bool changedFromStart() const override;

private:
    int finger_;
    Pose2 start_;
};

} // namespace prehensile::widgets
