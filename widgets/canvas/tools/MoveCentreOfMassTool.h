#pragma once

#include "canvas/tools/DragTool.h"
#include "model/Grasp.h"

namespace prehensile::widgets {

/// Drags the object's centre of mass (its loads' point of weight), in the object frame; the
/// object and the fingers stay where they are. One undo step per drag.
class MoveCentreOfMassTool : public DragTool {
public:
    MoveCentreOfMassTool(GraspDocument* document, const CanvasMouse& press);
    QCursor cursor() const override { return Qt::SizeAllCursor; }

protected:
    std::unique_ptr<DocumentCommand> commandFor(const CanvasMouse& mouse) override;
    bool changedFromStart() const override;

private:
    ObjectLoad start_;
};

} // namespace prehensile::widgets
