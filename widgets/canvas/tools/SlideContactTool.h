#pragma once

#include "canvas/tools/DragTool.h"
#include "document/GraspRef.h"

namespace prehensile::widgets {

/// Drags a contact along its link surface: its position along the link axis follows the mouse's
/// travel along the axis, kept on the link (between the joint and the link's end).
class SlideContactTool : public DragTool {
public:
    SlideContactTool(GraspDocument* document, const CanvasMouse& press, const GraspRef& contact,
                     const Eigen::Vector2d& axis);
    QCursor cursor() const override;

protected:
    std::unique_ptr<DocumentCommand> commandFor(const CanvasMouse& mouse) override;
    bool changedFromStart() const override;

private:
    GraspRef contact_;
    Eigen::Vector2d axis_;
    double start_;
    double lowest_;
    double highest_;
};

} // namespace prehensile::widgets
