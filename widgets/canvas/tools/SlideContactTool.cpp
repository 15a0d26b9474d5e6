#include "canvas/tools/SlideContactTool.h"

#include "canvas/tools/CanvasCursors.h"
#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"

#include <algorithm>
#include <limits>

namespace prehensile::widgets {

SlideContactTool::SlideContactTool(GraspDocument* document, const CanvasMouse& press, const GraspRef& contact,
                                   const Eigen::Vector2d& axis)
    : DragTool(document, press), contact_(contact), axis_(axis), start_(document->contact(contact).position),
      lowest_(-std::numeric_limits<double>::infinity()), highest_(std::numeric_limits<double>::infinity())
{
    if (contact.joint >= 0) {
        // Keep the contact on its link, or where it already is when it sits beyond it.
        const double length = document->grasp().fingers.at(contact.finger).joints.at(contact.joint).link.length;
        lowest_ = std::min(0.0, start_);
        highest_ = std::max(length, start_);
    }
}

QCursor SlideContactTool::cursor() const
{
    return CanvasCursors::along(axis_);
}

std::unique_ptr<DocumentCommand> SlideContactTool::commandFor(const CanvasMouse& mouse)
{
    const double after = std::clamp(start_ + (mouse.model - press_.model).dot(axis_), lowest_, highest_);
    return slideContactCommand(document_, contact_, start_, after, serial_);
}

bool SlideContactTool::changedFromStart() const
{
    return document_->contact(contact_).position != start_;
}

} // namespace prehensile::widgets
