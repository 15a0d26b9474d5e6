#include "canvas/tools/MoveCentreOfMassTool.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "model/Validation.h"

#include <Eigen/Geometry>
#include <QObject>

namespace prehensile::widgets {

MoveCentreOfMassTool::MoveCentreOfMassTool(GraspDocument* document, const CanvasMouse& press)
    : DragTool(document, press), start_(document->grasp().load)
{
}

std::unique_ptr<DocumentCommand> MoveCentreOfMassTool::commandFor(const CanvasMouse& mouse)
{
    // The drag is in the base frame; the centre of mass is kept in the object frame.
    const Eigen::Vector2d d = Eigen::Rotation2Dd(-document_->grasp().objectPose.theta) * (mouse.model - press_.model);
    ObjectLoad after = start_;
    after.centreOfMass += d;
    if (!validateLoad(after).empty()) {
        return nullptr; // past the file's limits: the drag stops there
    }
    return editLoadCommand(document_, start_, after, serial_, QObject::tr("Move centre of mass"));
}

bool MoveCentreOfMassTool::changedFromStart() const
{
    return !(document_->grasp().load == start_);
}

} // namespace prehensile::widgets
