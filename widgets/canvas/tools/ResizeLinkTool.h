#pragma once

#include "canvas/tools/DragTool.h"

namespace prehensile::widgets {

/// Shift-drags a link's end along the link: changes its length (never below 0.5 mm).
class ResizeLinkTool : public DragTool {
public:
    ResizeLinkTool(GraspDocument* document, const CanvasMouse& press, int finger, int joint,
                   const Eigen::Vector2d& axis);
    QCursor cursor() const override;

protected:
    std::unique_ptr<DocumentCommand> commandFor(const CanvasMouse& mouse) override;
    bool changedFromStart() const override;

private:
    int finger_;
    int joint_;
    Eigen::Vector2d axis_;
    double start_;
};

} // namespace prehensile::widgets
