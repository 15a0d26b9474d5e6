#pragma once

#include "commands/ValueCommand.h"
#include "model/Grasp.h"

#include <memory>
#include <string>

namespace prehensile::widgets {

// The editor's value edits, each a ValueCommand: the gesture `serial` merges the commands of one
// drag or slider drag (0: never merge). The ones that move what the fingers rest on (the object
// frame, a finger base, a link length, the outline) keep the fingers closed when that is on.

using CommandPtr = std::unique_ptr<DocumentCommand>;

/// The object frame (canvas drag, arrow keys, Object page).
CommandPtr moveObjectCommand(GraspDocument* document, const Pose2& before, const Pose2& after, int serial = 0);
/// A finger's base pose.
CommandPtr moveFingerCommand(GraspDocument* document, int finger, const Pose2& before, const Pose2& after,
                             int serial = 0);
/// A joint's q0 (turning it on the canvas).
CommandPtr moveJointCommand(GraspDocument* document, int finger, int joint, double before, double after,
                            int serial = 0);
/// A link's length.
CommandPtr resizeLinkCommand(GraspDocument* document, int finger, int joint, double before, double after,
                             int serial = 0);
/// A contact's position along its link.
CommandPtr slideContactCommand(GraspDocument* document, const GraspRef& contact, double before, double after,
                               int serial = 0);
/// All parameters of a contact (Contact page); `text` names the field for the History.
CommandPtr editContactCommand(GraspDocument* document, const GraspRef& contact, const Contact& before,
                              const Contact& after, int serial = 0, const QString& text = {});
/// All parameters of a joint (Joint page); a new link length keeps the fingers closed, a new q0
/// is the user's own posture.
CommandPtr editJointCommand(GraspDocument* document, int finger, int joint, const Joint& before, const Joint& after,
                            int serial = 0, const QString& text = {});
/// A finger's name.
CommandPtr renameFingerCommand(GraspDocument* document, int finger, const std::string& before, const std::string& after,
                               int serial = 0);
/// The object outline (kind, size, vertices, placement): a handle drag or the Object page.
/// Contacts whose kappa_o follows the outline follow it.
CommandPtr editObjectShapeCommand(GraspDocument* document, const ObjectShape& before, const ObjectShape& after,
                                  int serial = 0, const QString& text = {});

/// The object's loads (mass, centre of mass, gravity, external wrench): the Object page, or a drag
/// of the centre of mass on the canvas. The fingers stay where they are.
CommandPtr editLoadCommand(GraspDocument* document, const ObjectLoad& before, const ObjectLoad& after, int serial = 0,
                           const QString& text = {});

} // namespace prehensile::widgets
