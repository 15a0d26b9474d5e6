#include "panels/KappaFromOutlineBox.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"

#include <QSignalBlocker>
#include <QUndoStack>

namespace prehensile::widgets {

KappaFromOutlineBox::KappaFromOutlineBox(GraspDocument* document, QWidget* parent)
    : QCheckBox(tr("κ_o from outline"), parent), document_(document)
{
    setObjectName(QStringLiteral("kappaFromOutline"));
    setToolTip(tr("Take κ_o from the object outline at the contact, updated as things move"));
    connect(this, &QCheckBox::toggled, this, &KappaFromOutlineBox::toggledByUser);
}

void KappaFromOutlineBox::setTarget(const GraspRef& contact)
{
    target_ = contact;
    refresh();
}

void KappaFromOutlineBox::refresh()
{
    const bool ok = target_.kind == RefKind::Contact && document_->isValidRef(target_);
    const bool hasOutline = document_->grasp().objectShape.kind != OutlineKind::None;
    const QSignalBlocker block(this);
    setChecked(ok && document_->contact(target_).kappaObjectFromOutline);
    setEnabled(ok && (hasOutline || isChecked()));
}

void KappaFromOutlineBox::toggledByUser(bool on)
{
    if (target_.kind != RefKind::Contact || !document_->isValidRef(target_)) {
        return;
    }
    const Contact before = document_->contact(target_);
    Contact after = before;
    after.kappaObjectFromOutline = on;
    document_->undoStack()->push(
        editContactCommand(document_, target_, before, after, 0, on ? tr("κ_o from outline") : tr("κ_o set by hand"))
            .release());
}

} // namespace prehensile::widgets
