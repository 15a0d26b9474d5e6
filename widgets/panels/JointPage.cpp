#include "panels/JointPage.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "document/Units.h"
#include "model/Validation.h"
#include "panels/ProfileSection.h"
#include "panels/WheelGuard.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace prehensile::widgets {

namespace {

FieldSpec angleSpec(double lo, double hi)
{
    return {QStringLiteral("°"), degPerRad, 2, -3600.0, 3600.0, SliderScale::Linear, lo, hi, 1.0};
}

FieldSpec lengthSpec(double lo, double hi)
{
    return {QStringLiteral("mm"), mmPerMetre, 3, -1e4, 1e4, SliderScale::Linear, lo, hi, 0.5};
}

} // namespace

JointPage::JointPage(GraspDocument* document, QWidget* parent) : PropertyPage(document, tr("Joint and link"), parent)
{
    type_ = new QComboBox(this);
    wheelOnlyWhenFocused(type_);
    type_->setObjectName(QStringLiteral("type"));
    type_->addItems({tr("Revolute"), tr("Prismatic")});
    addRow(tr("Type"), type_);
    connect(type_, &QComboBox::activated, this, [this](int index) {
        Joint j = document_->grasp().fingers.at(target_.finger).joints.at(target_.joint);
        j.type = index == 0 ? JointType::Revolute : JointType::Prismatic;
        j.initialValue = 0.0; // q0 changes meaning (rad <-> m)
        push(j, tr("Change joint type"), nullptr);
    });
    offsetAngle_ = jointField(tr("Offset angle"), angleSpec(-180.0, 180.0), QStringLiteral("offsetAngle"),
                              tr("Edit offset angle"), [](Joint& j, double v) { j.offsetAngle = v; });
    initialValue_ = jointField(tr("q₀ (to previous link)"), angleSpec(-180.0, 180.0), QStringLiteral("initialValue"),
                               tr("Move joint"), [](Joint& j, double v) { j.initialValue = v; });
    initialValue_->setToolTip(tr("The joint value in the drawn posture, measured from the previous link (the finger "
                                 "base for the first joint), after the offset angle"));
    stiffness_ =
        jointField(tr("s_a"), {QStringLiteral("Nm/rad"), 1.0, 4, -1e9, 1e9, SliderScale::Log, 0.01, 1000.0, 0.5},
                   QStringLiteral("stiffness"), tr("Edit s_a"), [](Joint& j, double v) { j.stiffness = v; });
    length_ = jointField(tr("Link length"), lengthSpec(1.0, 120.0), QStringLiteral("length"), tr("Change link length"),
                         [](Joint& j, double v) { j.link.length = v; });
    thickness_ = jointField(tr("Link thickness"), lengthSpec(0.0, 30.0), QStringLiteral("thickness"),
                            tr("Change link thickness"), [](Joint& j, double v) { j.link.thickness = v; });
    closing_ = new QComboBox(this);
    wheelOnlyWhenFocused(closing_);
    closing_->setObjectName(QStringLiteral("closingDirection"));
    closing_->addItems({tr("Automatic"), tr("q increases"), tr("q decreases")});
    closing_->setToolTip(tr("The sense in which Close Hand moves this joint. Automatic: towards the side the "
                            "contacts of this link and the links after it face."));
    addRow(tr("Closes"), closing_);
    connect(closing_, &QComboBox::activated, this, [this](int index) {
        Joint j = document_->grasp().fingers.at(target_.finger).joints.at(target_.joint);
        j.closingDirection = index == 0 ? 0 : (index == 1 ? 1 : -1);
        push(j, tr("Change closing direction"), nullptr);
    });
    minValue_ = limitField(tr("q min"), QStringLiteral("minValue"), false);
    maxValue_ = limitField(tr("q max"), QStringLiteral("maxValue"), true);
    profile_ = new ProfileSection(
        this, outerLayout(),
        [this](const QString& label, const FieldSpec& spec, const QString& name, QFormLayout* into) {
            return addField(label, spec, name, into);
        },
        [this](const Joint& after, const QString& what, ValueField* field) { push(after, what, field); },
        [this]() -> const Joint* {
            if (!document_->isValidRef(target_) || target_.joint < 0) {
                return nullptr;
            }
            return &document_->grasp().fingers.at(target_.finger).joints.at(target_.joint);
        });
    outerLayout()->addStretch(1);
}

QLineEdit* JointPage::limitField(const QString& label, const QString& name, bool upper)
{
    auto* field = new QLineEdit(this);
    field->setObjectName(name);
    field->setPlaceholderText(tr("none"));
    field->setToolTip(upper ? tr("The joint's upper limit q_max, measured like q₀ (empty: none). Close Hand stops the "
                                 "joint there; a q₀ above it is a layout error.")
                            : tr("The joint's lower limit q_min, measured like q₀ (empty: none). Close Hand stops the "
                                 "joint there; a q₀ below it is a layout error."));
    addRow(label, field);
    connect(field, &QLineEdit::editingFinished, this, [this, field, upper] { editLimit(field, upper); });
    return field;
}

void JointPage::editLimit(QLineEdit* field, bool upper)
{
    if (!document_->isValidRef(target_) || target_.joint < 0) {
        return;
    }
    if (!field->isModified()) {
        return; // focus passed through: the shown, rounded value is not an edit
    }
    field->setModified(false);
    Joint after = document_->grasp().fingers.at(target_.finger).joints.at(target_.joint);
    const double none = upper ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    QString text = field->text().trimmed();
    for (const QString& unit : {QStringLiteral("°"), QStringLiteral("deg"), QStringLiteral("mm")}) {
        if (text.endsWith(unit)) {
            text = text.chopped(unit.size()).trimmed();
        }
    }
    double si = none;
    if (!text.isEmpty()) {
        bool ok = false;
        double shown = QLocale().toDouble(text, &ok);
        if (!ok) {
            shown = text.toDouble(&ok);
        }
        if (!ok || !std::isfinite(shown)) {
            lastErrorBox(field, tr("%1: expected a number or nothing (no limit), got \"%2\"")
                                    .arg(upper ? QStringLiteral("q_max") : QStringLiteral("q_min"), text));
            return;
        }
        si = shown / (after.type == JointType::Revolute ? degPerRad : mmPerMetre);
    }
    double& limit = upper ? after.maxValue : after.minValue;
    if (limit == si) {
        return;
    }
    limit = si;
    push(after, upper ? tr("Change upper joint limit") : tr("Change lower joint limit"), nullptr);
    refresh();
}

void JointPage::lastErrorBox(QLineEdit* field, const QString& message)
{
    field->setToolTip(message);
    refresh();
    emit rejected(message);
}

void JointPage::showLimit(QLineEdit* field, double si, JointType type)
{
    if (field->hasFocus() && field->isModified()) {
        return; // being typed
    }
    const QSignalBlocker block(field);
    if (!std::isfinite(si)) {
        field->clear();
        return;
    }
    const bool revolute = type == JointType::Revolute;
    // The digits the q0 field shows: 2 decimals of a degree, 3 of a mm.
    field->setText(QLocale().toString(si * (revolute ? degPerRad : mmPerMetre), 'f', revolute ? 2 : 3) +
                   (revolute ? QStringLiteral(" °") : QStringLiteral(" mm")));
}

ValueField* JointPage::jointField(const QString& label, const FieldSpec& spec, const QString& name, const QString& what,
                                  std::function<void(Joint&, double)> apply)
{
    ValueField* field = addField(label, spec, name);
    connect(field, &ValueField::edited, this, [this, field, what, apply](double v) { edit(field, what, apply, v); });
    return field;
}

void JointPage::edit(ValueField* field, const QString& what, const std::function<void(Joint&, double)>& apply,
                     double value)
{
    if (!document_->isValidRef(target_)) {
        return;
    }
    Joint after = document_->grasp().fingers.at(target_.finger).joints.at(target_.joint);
    apply(after, value);
    push(after, what, field);
}

void JointPage::push(const Joint& after, const QString& what, ValueField* field)
{
    if (!accept(validateJoint(after, jointPath(target_.finger, target_.joint)), field)) {
        return;
    }
    const Joint& before = document_->grasp().fingers.at(target_.finger).joints.at(target_.joint);
    document_->undoStack()->push(
        editJointCommand(document_, target_.finger, target_.joint, before, after, serial(), what).release());
}

void JointPage::applyUnits(JointType type)
{
    if (type == JointType::Revolute) {
        initialValue_->setSpec(angleSpec(-180.0, 180.0));
        stiffness_->setSpec({QStringLiteral("Nm/rad"), 1.0, 4, -1e9, 1e9, SliderScale::Log, 0.01, 1000.0, 0.5});
    } else {
        initialValue_->setSpec(lengthSpec(-50.0, 50.0));
        stiffness_->setSpec({QStringLiteral("N/m"), 1.0, 3, -1e9, 1e9, SliderScale::Log, 1.0, 1e6, 10.0});
    }
    shownType_ = type;
}

void JointPage::refresh()
{
    if (!document_->isValidRef(target_) || target_.joint < 0) {
        return;
    }
    const Joint& j = document_->grasp().fingers.at(target_.finger).joints.at(target_.joint);
    if (j.type != shownType_) {
        applyUnits(j.type);
    }
    {
        const QSignalBlocker block(type_);
        type_->setCurrentIndex(j.type == JointType::Revolute ? 0 : 1);
    }
    {
        const QSignalBlocker block(closing_);
        closing_->setCurrentIndex(j.closingDirection == 0 ? 0 : (j.closingDirection > 0 ? 1 : 2));
    }
    offsetAngle_->setValue(j.offsetAngle);
    initialValue_->setValue(j.initialValue);
    stiffness_->setValue(j.stiffness);
    length_->setValue(j.link.length);
    thickness_->setValue(j.link.thickness);
    showLimit(minValue_, j.minValue, j.type);
    showLimit(maxValue_, j.maxValue, j.type);
    profile_->refresh(j);
}

} // namespace prehensile::widgets
