#include "commands/ValueCommands.h"

#include "document/GraspDocument.h"
#include "geometry/ContactGeometry.h"

namespace prehensile::widgets {

namespace {

template <typename Value> bool always(const Value&, const Value&)
{
    return true;
}

bool linkLengthChanges(const Joint& before, const Joint& after)
{
    return before.link.length != after.link.length;
}

template <typename Value>
CommandPtr make(GraspDocument* document, CommandId kind, const GraspRef& target, const QString& text,
                const Value& before, const Value& after, typename ValueCommand<Value>::Apply apply,
                typename ValueCommand<Value>::MovesSupport movesSupport, int serial)
{
    return std::make_unique<ValueCommand<Value>>(document, kind, target, text, before, after, std::move(apply),
                                                 movesSupport, serial);
}

} // namespace

CommandPtr moveObjectCommand(GraspDocument* document, const Pose2& before, const Pose2& after, int serial)
{
    return make<Pose2>(
        document, CommandId::MoveObject, GraspRef::object(), QObject::tr("Move object frame"), before, after,
        [](GraspDocument& d, const Pose2& v) { d.setObjectPose(v); }, &always<Pose2>, serial);
}

CommandPtr moveFingerCommand(GraspDocument* document, int finger, const Pose2& before, const Pose2& after, int serial)
{
    return make<Pose2>(
        document, CommandId::MoveFinger, GraspRef::fingerRef(finger), QObject::tr("Move finger"), before, after,
        [finger](GraspDocument& d, const Pose2& v) { d.setFingerBase(finger, v); }, &always<Pose2>, serial);
}

CommandPtr moveJointCommand(GraspDocument* document, int finger, int joint, double before, double after, int serial)
{
    return make<double>(
        document, CommandId::MoveJoint, GraspRef::jointRef(finger, joint), QObject::tr("Move joint"), before, after,
        [finger, joint](GraspDocument& d, double v) { d.setJointValue(finger, joint, v); }, nullptr, serial);
}

CommandPtr resizeLinkCommand(GraspDocument* document, int finger, int joint, double before, double after, int serial)
{
    return make<double>(
        document, CommandId::ResizeLink, GraspRef::linkEnd(finger, joint), QObject::tr("Change link length"), before,
        after, [finger, joint](GraspDocument& d, double v) { d.setLinkLength(finger, joint, v); }, &always<double>,
        serial);
}

CommandPtr slideContactCommand(GraspDocument* document, const GraspRef& contact, double before, double after,
                               int serial)
{
    // The whole contact is the command's value, so that undo also gives back where it lay: a contact
    // on a box face slides along it; one on a profile segment is pinned where it is slid to.
    Contact from = document->contact(contact);
    from.position = before;
    Contact to = from;
    if (to.on == ContactPlace::BoxFace) {
        to.arc = after;
    }
    to.position = after;
    keepHandEdits(from, to);
    return make<Contact>(
        document, CommandId::SlideContact, contact, QObject::tr("Slide contact"), from, to,
        [contact](GraspDocument& d, const Contact& v) { d.setContact(contact, v); }, nullptr, serial);
}

CommandPtr editContactCommand(GraspDocument* document, const GraspRef& contact, const Contact& before,
                              const Contact& after, int serial, const QString& text)
{
    Contact kept = after; // a value set by hand stops following (ContactGeometry.h)
    keepHandEdits(before, kept);
    return make<Contact>(
        document, CommandId::EditContact, contact, text.isEmpty() ? QObject::tr("Edit contact") : text, before, kept,
        [contact](GraspDocument& d, const Contact& v) { d.setContact(contact, v); }, nullptr, serial);
}

CommandPtr editJointCommand(GraspDocument* document, int finger, int joint, const Joint& before, const Joint& after,
                            int serial, const QString& text)
{
    return make<Joint>(
        document, CommandId::EditJoint, GraspRef::jointRef(finger, joint),
        text.isEmpty() ? QObject::tr("Edit joint") : text, before, after,
        [finger, joint](GraspDocument& d, const Joint& v) { d.setJoint(finger, joint, v); }, &linkLengthChanges,
        serial);
}

CommandPtr renameFingerCommand(GraspDocument* document, int finger, const std::string& before, const std::string& after,
                               int serial)
{
    return make<std::string>(
        document, CommandId::RenameFinger, GraspRef::fingerRef(finger), QObject::tr("Rename finger"), before, after,
        [finger](GraspDocument& d, const std::string& v) { d.setFingerName(finger, v); }, nullptr, serial);
}

CommandPtr editObjectShapeCommand(GraspDocument* document, const ObjectShape& before, const ObjectShape& after,
                                  int serial, const QString& text)
{
    return make<ObjectShape>(
        document, CommandId::EditObjectShape, GraspRef::object(),
        text.isEmpty() ? QObject::tr("Edit object outline") : text, before, after,
        [](GraspDocument& d, const ObjectShape& v) { d.setObjectShape(v); }, &always<ObjectShape>, serial);
}

CommandPtr editLoadCommand(GraspDocument* document, const ObjectLoad& before, const ObjectLoad& after, int serial,
                           const QString& text)
{
    return make<ObjectLoad>(
        document, CommandId::EditLoad, GraspRef::object(), text.isEmpty() ? QObject::tr("Edit load") : text, before,
        after, [](GraspDocument& d, const ObjectLoad& v) { d.setLoad(v); }, nullptr, serial);
}

} // namespace prehensile::widgets
