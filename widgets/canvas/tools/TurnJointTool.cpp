#include "canvas/tools/TurnJointTool.h"

#include "canvas/tools/CanvasCursors.h"
#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"

#include <cmath>
#include <numbers>

namespace prehensile::widgets {

namespace {

double angleOf(const Eigen::Vector2d& v)
{
    return std::atan2(v.y(), v.x());
}

double wrapToPi(double a)
{
    return std::remainder(a, 2.0 * std::numbers::pi);
}

} // namespace

TurnJointTool::TurnJointTool(GraspDocument* document, const CanvasMouse& press, int finger, int joint,
                             const Eigen::Vector2d& pivot, const Eigen::Vector2d& axis)
    : DragTool(document, press), finger_(finger), joint_(joint),
      revolute_(document->grasp().fingers.at(finger).joints.at(joint).type == JointType::Revolute), pivot_(pivot),
      axis_(axis), start_(document->grasp().fingers.at(finger).joints.at(joint).initialValue),
      lastAngle_(angleOf(press.model - pivot))
{
}

QCursor TurnJointTool::cursor() const
{
    return revolute_ ? CanvasCursors::rotate() : CanvasCursors::along(axis_);
}

std::unique_ptr<DocumentCommand> TurnJointTool::commandFor(const CanvasMouse& mouse)
{
    double after = start_;
    if (revolute_) {
        const Eigen::Vector2d r = mouse.model - pivot_;
        if (r.norm() < 1e-9) {
            return nullptr;
        }
        const double angle = angleOf(r);
        turned_ += wrapToPi(angle - lastAngle_);
        lastAngle_ = angle;
        after = start_ + turned_;
    } else {
        after = start_ + (mouse.model - press_.model).dot(axis_);
    }
    return moveJointCommand(document_, finger_, joint_, start_, after, serial_);
}

bool TurnJointTool::changedFromStart() const
{
    return document_->grasp().fingers.at(finger_).joints.at(joint_).initialValue != start_;
}

} // namespace prehensile::widgets
