#include "canvas/tools/SelectTool.h"

#include "canvas/tools/CanvasCursors.h"
#include "canvas/tools/MoveCentreOfMassTool.h"
#include "canvas/tools/MoveFingerTool.h"
#include "canvas/tools/MoveObjectTool.h"
#include "canvas/tools/OutlineHandleTool.h"
#include "canvas/tools/ResizeLinkTool.h"
#include "canvas/tools/SlideContactTool.h"
#include "canvas/tools/TurnJointTool.h"
#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "document/Units.h"
#include "geometry/OutlineHandles.h"
#include "model/Validation.h"

#include <Eigen/Geometry>

#include <QUndoStack>
#include <algorithm>

namespace prehensile::widgets {

SelectTool::SelectTool(GraspDocument* document) : document_(document) {}

Eigen::Vector2d SelectTool::slideAxis(const GraspRef& contact, const std::vector<FingerItem>& fingers)
{
    const FingerItem& f = fingers.at(contact.finger);
    if (contact.joint < 0) {
        return f.frames().base.block<2, 1>(0, 0);
    }
    return f.links().at(contact.joint).axis;
}

QCursor SelectTool::cursorFor(const GraspRef& target, const std::vector<FingerItem>& fingers) const
{
    switch (target.kind) {
    case RefKind::None:
        return Qt::ArrowCursor;
    case RefKind::Object:
    case RefKind::Finger:
    case RefKind::OutlineHandle:
    case RefKind::CentreOfMass:
        return Qt::SizeAllCursor;
    case RefKind::Joint: {
        const FingerItem::LinkShape& link = fingers.at(target.finger).links().at(target.joint);
        return link.type == JointType::Revolute ? CanvasCursors::rotate() : CanvasCursors::along(link.axis);
    }
    case RefKind::LinkEnd:
        return CanvasCursors::along(fingers.at(target.finger).links().at(target.joint).axis);
    case RefKind::Contact:
        return CanvasCursors::along(slideAxis(target, fingers));
    }
    return Qt::ArrowCursor;
}

std::unique_ptr<DragTool> SelectTool::press(const GraspRef& target, const CanvasMouse& mouse,
                                            const std::vector<FingerItem>& fingers) const
{
    switch (target.kind) {
    case RefKind::None:
        return nullptr;
    case RefKind::Object:
        return std::make_unique<MoveObjectTool>(document_, mouse);
    case RefKind::OutlineHandle:
        return std::make_unique<OutlineHandleTool>(document_, mouse, target.handle);
    case RefKind::CentreOfMass:
        return std::make_unique<MoveCentreOfMassTool>(document_, mouse);
    case RefKind::Finger:
        return std::make_unique<MoveFingerTool>(document_, mouse, target.finger);
    case RefKind::Joint: {
        const FingerItem::LinkShape& link = fingers.at(target.finger).links().at(target.joint);
        return std::make_unique<TurnJointTool>(document_, mouse, target.finger, target.joint, link.start, link.axis);
    }
    case RefKind::LinkEnd: {
        const FingerItem::LinkShape& link = fingers.at(target.finger).links().at(target.joint);
        return std::make_unique<ResizeLinkTool>(document_, mouse, target.finger, target.joint, link.axis);
    }
    case RefKind::Contact:
        return std::make_unique<SlideContactTool>(document_, mouse, target, slideAxis(target, fingers));
    }
    return nullptr;
}

bool SelectTool::nudge(const GraspRef& selection, int dx, int dy, bool coarse, bool autoRepeat)
{
    if (selection.isNone() || !document_->isValidRef(selection)) {
        return false;
    }
    if (!autoRepeat || nudgeSerial_ == 0) {
        nudgeSerial_ = document_->nextGestureSerial();
    }
    const double lengthStep = fromMm(coarse ? 1.0 : 0.1);
    const double angleStep = fromDeg(coarse ? 5.0 : 0.5);
    const int along = dx != 0 ? dx : dy;
    QUndoStack* stack = document_->undoStack();
    const Grasp& g = document_->grasp();
    switch (selection.kind) {
    case RefKind::None:
        return false;
    case RefKind::Object: {
        const Pose2 before = g.objectPose;
        const Pose2 after{before.x + dx * lengthStep, before.y + dy * lengthStep, before.theta};
        stack->push(moveObjectCommand(document_, before, after, nudgeSerial_).release());
        return true;
    }
    case RefKind::CentreOfMass: {
        // Arrow keys move it in the base frame, as a drag does.
        const ObjectLoad before = g.load;
        ObjectLoad after = before;
        after.centreOfMass += Eigen::Rotation2Dd(-g.objectPose.theta) * (lengthStep * Eigen::Vector2d(dx, dy));
        if (!validateLoad(after).empty()) {
            return false;
        }
        stack->push(
            editLoadCommand(document_, before, after, nudgeSerial_, QObject::tr("Move centre of mass")).release());
        return true;
    }
    case RefKind::OutlineHandle: {
        const std::vector<OutlineHandle> handles = outlineHandles(g.objectShape, g.objectPose);
        const Eigen::Vector2d target =
            handles.at(static_cast<std::size_t>(selection.handle)).point + lengthStep * Eigen::Vector2d(dx, dy);
        const std::optional<ObjectShape> moved =
            moveOutlineHandle(g.objectShape, g.objectPose, selection.handle, target);
        if (!moved) {
            return false;
        }
        stack->push(editObjectShapeCommand(document_, g.objectShape, *moved, nudgeSerial_).release());
        return true;
    }
    case RefKind::Finger: {
        const Pose2 before = g.fingers.at(selection.finger).base;
        const Pose2 after{before.x + dx * lengthStep, before.y + dy * lengthStep, before.theta};
        stack->push(moveFingerCommand(document_, selection.finger, before, after, nudgeSerial_).release());
        return true;
    }
    case RefKind::Joint: {
        const Joint& j = g.fingers.at(selection.finger).joints.at(selection.joint);
        const double step = j.type == JointType::Revolute ? angleStep : lengthStep;
        stack->push(moveJointCommand(document_, selection.finger, selection.joint, j.initialValue,
                                     j.initialValue + along * step, nudgeSerial_)
                        .release());
        return true;
    }
    case RefKind::LinkEnd: {
        const double before = g.fingers.at(selection.finger).joints.at(selection.joint).link.length;
        const double after = std::max(fromMm(0.5), before + along * lengthStep);
        stack->push(
            resizeLinkCommand(document_, selection.finger, selection.joint, before, after, nudgeSerial_).release());
        return true;
    }
    case RefKind::Contact: {
        const double before = document_->contact(selection).position;
        stack->push(
            slideContactCommand(document_, selection, before, before + along * lengthStep, nudgeSerial_).release());
        return true;
    }
    }
    return false;
}

} // namespace prehensile::widgets
