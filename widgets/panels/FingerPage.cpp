#include "panels/FingerPage.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "document/Units.h"
#include "model/Validation.h"

#include <QLabel>
#include <QLineEdit>
#include <QUndoStack>
#include <QVBoxLayout>

namespace prehensile::widgets {

FingerPage::FingerPage(GraspDocument* document, QWidget* parent) : PropertyPage(document, tr("Finger"), parent)
{
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("name"));
    name_->setMaxLength(static_cast<int>(GraspLimits::maxNameBytes)); // characters; the bytes are checked too
    addRow(tr("Name"), name_);
    connect(name_, &QLineEdit::editingFinished, this, [this] {
        if (!document_->isValidRef(target_)) {
            return;
        }
        const std::string before = document_->grasp().fingers.at(target_.finger).name;
        const std::string after = name_->text().toStdString();
        Grasp renamed = document_->grasp();
        renamed.fingers.at(target_.finger).name = after;
        if (!accept(validateTexts(renamed), nullptr)) { // longer than a file may hold
            name_->setText(QString::fromStdString(before));
            return;
        }
        if (before != after) {
            document_->undoStack()->push(renameFingerCommand(document_, target_.finger, before, after).release());
        }
    });
    const FieldSpec length{QStringLiteral("mm"), mmPerMetre, 3, -1e4, 1e4, SliderScale::Linear, -100.0, 100.0, 0.5};
    x_ = addField(tr("Base x"), length, QStringLiteral("baseX"));
    y_ = addField(tr("Base y"), length, QStringLiteral("baseY"));
    theta_ = addField(tr("Base θ"),
                      {QStringLiteral("°"), degPerRad, 2, -3600.0, 3600.0, SliderScale::Linear, -180.0, 180.0, 1.0},
                      QStringLiteral("baseTheta"));
    connect(x_, &ValueField::edited, this, [this](double v) { editBase(0, v); });
    connect(y_, &ValueField::edited, this, [this](double v) { editBase(1, v); });
    connect(theta_, &ValueField::edited, this, [this](double v) { editBase(2, v); });
    summary_ = new QLabel(this);
    summary_->setWordWrap(true);
    outerLayout()->addWidget(summary_);
    outerLayout()->addStretch(1);
}

void FingerPage::editBase(int component, double value)
{
    if (!document_->isValidRef(target_)) {
        return;
    }
    const Pose2 before = document_->grasp().fingers.at(target_.finger).base;
    Pose2 after = before;
    (component == 0 ? after.x : component == 1 ? after.y : after.theta) = value;
    accept({}, nullptr);
    document_->undoStack()->push(moveFingerCommand(document_, target_.finger, before, after, serial()).release());
}

void FingerPage::refresh()
{
    if (!document_->isValidRef(target_) || target_.finger < 0) {
        return;
    }
    const Finger& f = document_->grasp().fingers.at(target_.finger);
    if (!name_->hasFocus()) {
        name_->setText(QString::fromStdString(f.name));
    }
    x_->setValue(f.base.x);
    y_->setValue(f.base.y);
    theta_->setValue(f.base.theta);
    int contacts = static_cast<int>(f.baseContacts.size());
    for (const Joint& j : f.joints) {
        contacts += static_cast<int>(j.link.contacts.size());
    }
    summary_->setText(tr("%n joint(s), ", nullptr, static_cast<int>(f.joints.size())) +
                      tr("%n contact(s) (%1 on the palm)", nullptr, contacts).arg(f.baseContacts.size()));
}

} // namespace prehensile::widgets
