#include "window/EditController.h"

#include "commands/AddContactCommand.h"
#include "commands/AddFingerCommand.h"
#include "commands/AddJointCommand.h"
#include "commands/RemoveContactCommand.h"
#include "commands/RemoveFingerCommand.h"
#include "commands/RemoveJointCommand.h"
#include "document/ExampleGrasps.h"
#include "document/GraspDocument.h"
#include "geometry/FingerMirror.h"

#include <QUndoStack>
#include <algorithm>

namespace prehensile::widgets {

EditController::EditController(GraspDocument* document, QObject* parent) : QObject(parent), document_(document) {}

bool EditController::addFinger()
{
    const Grasp& g = document_->grasp();
    if (static_cast<int>(g.fingers.size()) >= GraspLimits::maxFingers) {
        return false;
    }
    double right = 0.0;
    for (const Finger& f : g.fingers) {
        right = std::max(right, f.base.x);
    }
    const int index = static_cast<int>(g.fingers.size());
    const GraspRef s = document_->selection();
    if (s.finger >= 0 && s.finger < index && document_->isValidRef(s)) {
        // The mirror image of the selected finger about the object's y axis.
        Finger m = mirroredFinger(g, g.fingers[static_cast<std::size_t>(s.finger)]);
        m.name = "finger " + std::to_string(index + 1);
        document_->undoStack()->push(new AddFingerCommand(document_, index, m));
        document_->setSelection(GraspRef::fingerRef(index));
        return true;
    }
    const Finger f = ExampleGrasps::defaultFinger("finger " + std::to_string(index + 1), {right + 0.020, 0.0, 0.0});
    document_->undoStack()->push(new AddFingerCommand(document_, index, f));
    return true;
}

bool EditController::canAddJoint() const
{
    const GraspRef s = document_->selection();
    return s.finger >= 0 && document_->isValidRef(s) &&
           static_cast<int>(document_->grasp().fingers.at(s.finger).joints.size()) < GraspLimits::maxJoints;
}

bool EditController::addJoint()
{
    if (!canAddJoint()) {
        return false;
    }
    const GraspRef s = document_->selection();
    const Finger& f = document_->grasp().fingers.at(s.finger);
    const int index = s.joint >= 0 ? s.joint + 1 : static_cast<int>(f.joints.size());
    Joint j = ExampleGrasps::defaultJoint(0.025);
    if (!f.joints.empty()) {
        const Joint& like = f.joints.at(std::max(0, index - 1));
        j.link.thickness = like.link.thickness;
        j.stiffness = like.type == JointType::Revolute ? like.stiffness : j.stiffness;
    }
    document_->undoStack()->push(new AddJointCommand(document_, s.finger, index, j));
    return true;
}

bool EditController::canAddContact() const
{
    const GraspRef s = document_->selection();
    if (s.finger < 0 || !document_->isValidRef(s)) {
        return false;
    }
    const Finger& f = document_->grasp().fingers.at(s.finger);
    const auto& list = s.joint >= 0 ? f.joints.at(s.joint).link.contacts : f.baseContacts;
    return static_cast<int>(list.size()) < GraspLimits::maxContactsPerLink;
}

bool EditController::addContact()
{
    if (!canAddContact()) {
        return false;
    }
    const GraspRef s = document_->selection();
    const Finger& f = document_->grasp().fingers.at(s.finger);
    Contact c;
    int index = 0;
    if (s.joint >= 0) {
        const Link& link = f.joints.at(s.joint).link;
        c = link.contacts.empty()
                ? ExampleGrasps::defaultContact(0.5 * link.length, 0.5 * link.thickness + 0.001, Side::Left)
                : link.contacts.back();
        if (!link.contacts.empty()) {
            c.position = std::min(link.length, c.position + 0.25 * link.length);
        }
        index = static_cast<int>(link.contacts.size());
    } else {
        c = ExampleGrasps::defaultContact(0.0, 0.004, Side::Left);
        index = static_cast<int>(f.baseContacts.size());
    }
    document_->undoStack()->push(new AddContactCommand(document_, GraspRef::contactRef(s.finger, s.joint, index), c));
    return true;
}

bool EditController::canRemove() const
{
    const GraspRef s = document_->selection();
    return document_->isValidRef(s) && (s.kind == RefKind::Finger || s.kind == RefKind::Joint ||
                                        s.kind == RefKind::LinkEnd || s.kind == RefKind::Contact);
}

bool EditController::removeSelected()
{
    if (!canRemove()) {
        return false;
    }
    const GraspRef s = document_->selection();
    const Grasp& g = document_->grasp();
    QUndoStack* stack = document_->undoStack();
    switch (s.kind) {
    case RefKind::Finger:
        stack->push(new RemoveFingerCommand(document_, s.finger, g.fingers.at(s.finger)));
        break;
    case RefKind::Joint:
    case RefKind::LinkEnd:
        stack->push(new RemoveJointCommand(document_, s.finger, s.joint, g.fingers.at(s.finger).joints.at(s.joint)));
        break;
    case RefKind::Contact:
        stack->push(new RemoveContactCommand(document_, s, document_->contact(s)));
        break;
    default:
        return false;
    }
    document_->setSelection({});
    return true;
}

} // namespace prehensile::widgets
