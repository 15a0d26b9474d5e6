#include "commands/SnapContactCommand.h"

#include "document/GraspDocument.h"
#include "geometry/ContactGeometry.h"
#include "geometry/OutlineContacts.h"

namespace prehensile::widgets {

SnapContactCommand::SnapContactCommand(GraspDocument* document, const Grasp& before, const Grasp& after)
    : ReplaceGraspCommand(document, QObject::tr("Snap contact to outline"), before, after)
{
}

std::unique_ptr<SnapContactCommand> SnapContactCommand::create(GraspDocument* document, const GraspRef& contact,
                                                               QString* why)
{
    auto fail = [why](const QString& message) {
        if (why != nullptr) {
            *why = message;
        }
        return nullptr;
    };
    if (contact.kind != RefKind::Contact || !document->isValidRef(contact)) {
        return fail(QObject::tr("Select a contact to snap it to the outline."));
    }
    const Grasp& g = document->grasp();
    if (g.objectShape.kind == OutlineKind::None) {
        return fail(QObject::tr("The object has no outline to snap to: give it one in Properties."));
    }
    const ContactRef ref{contact.finger, contact.joint, contact.contact};
    SnapResult snap;
    try {
        snap = snapContactToOutline(g, ref);
    } catch (const std::exception& e) {
        return fail(QString::fromUtf8(e.what()));
    }
    if (!snap.contact) {
        return fail(QString::fromStdString(snap.message));
    }
    Grasp after = g;
    Finger& f = after.fingers.at(contact.finger);
    auto& list = contact.joint < 0 ? f.baseContacts : f.joints.at(contact.joint).link.contacts;
    list.at(contact.contact) = *snap.contact;
    deriveContactGeometry(after);
    if (after == g) {
        return fail(QObject::tr("The contact already touches the outline."));
    }
    return std::unique_ptr<SnapContactCommand>(new SnapContactCommand(document, g, after));
}

} // namespace prehensile::widgets
