#pragma once

#include "document/GraspRef.h"

#include <QCheckBox>

namespace prehensile::widgets {

class GraspDocument;

/// "κ_o from outline" for one contact (Contact::kappaObjectFromOutline): when on, the contact's
/// kappa_o is the outline's curvature at the contact, re-applied after every edit as part of the
/// same undo step. Toggling it is one undoable edit. Disabled when the object has no outline.
class KappaFromOutlineBox : public QCheckBox {
    Q_OBJECT
public:
    explicit KappaFromOutlineBox(GraspDocument* document, QWidget* parent = nullptr);

    void setTarget(const GraspRef& contact);
    void refresh();

private:
    void toggledByUser(bool on);

    GraspDocument* document_;
    GraspRef target_;
};

} // namespace prehensile::widgets
