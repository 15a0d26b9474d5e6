#pragma once

#include "canvas/tools/DragTool.h"
#include "model/Pose2.h"

namespace prehensile::widgets {

/// Drags the object reference frame (and the outline placed in it).
class MoveObjectTool : public DragTool {
public:
    MoveObjectTool(GraspDocument* document, const CanvasMouse& press);
    QCursor cursor() const override { return Qt::SizeAllCursor; }

protected:
    std::unique_ptr<DocumentCommand> commandFor(const CanvasMouse& mouse) override;
    bool changedFromStart() const override;

private:
    Pose2 start_;
};

} // namespace prehensile::widgets
