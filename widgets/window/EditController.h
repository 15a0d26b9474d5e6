#pragma once

#include <QObject>

namespace prehensile::widgets {

class GraspDocument;

/// Structural edits: add and remove fingers, joints and contacts, each one undoable command.
/// What is added goes next to the selection (a joint after the selected one, a contact on the
/// selected link) and becomes the selection.
class EditController : public QObject {
    Q_OBJECT
public:
    explicit EditController(GraspDocument* document, QObject* parent = nullptr);

    bool addFinger();
    bool addJoint();
    bool addContact();
    bool removeSelected();

    bool canAddJoint() const;
    bool canAddContact() const;
    bool canRemove() const;

private:
    GraspDocument* document_;
};

} // namespace prehensile::widgets
