#include "panels/ContactPage.h"

#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "document/Units.h"
#include "mechanics/Actuation.h"
#include "model/JointCoupling.h"
#include "model/Validation.h"
#include "panels/KappaFromOutlineBox.h"
#include "panels/WheelGuard.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>

namespace prehensile::widgets {

namespace {

FieldSpec lengthSpec(double lo, double hi)
{
    return {QStringLiteral("mm"), mmPerMetre, 3, -1e4, 1e4, SliderScale::Linear, lo, hi, 0.1};
}

FieldSpec curvatureSpec()
{
    return {QStringLiteral("1/m"), 1.0, 2, -1e6, 1e6, SliderScale::Linear, -500.0, 1000.0, 5.0};
}

FieldSpec logSpec(const QString& unit, double lo, double hi, double step, int decimals)
{
    return {unit, 1.0, decimals, -1e9, 1e9, SliderScale::Log, lo, hi, step};
}

} // namespace

ContactPage::ContactPage(GraspDocument* document, QWidget* parent) : PropertyPage(document, tr("Contact"), parent)
{
    position_ = contactField(tr("Position"), lengthSpec(0.0, 100.0), QStringLiteral("position"), tr("Move contact"),
                             [](Contact& c, double v) { c.position = v; });
    side_ = new QComboBox(this);
    wheelOnlyWhenFocused(side_);
    side_->setObjectName(QStringLiteral("side"));
    side_->addItems({tr("Left of the link"), tr("Right of the link")});
    addRow(tr("Side"), side_);
    connect(side_, &QComboBox::activated, this, [this](int index) {
        Contact c = document_->contact(target_);
        c.side = index == 0 ? Side::Left : Side::Right;
        if (accept(validateContact(c, contactPath(target_.finger, target_.joint, target_.contact)), nullptr)) {
            document_->undoStack()->push(
                editContactCommand(document_, target_, document_->contact(target_), c, 0).release());
        }
    });
    surfaceOffset_ = contactField(tr("Surface offset"), lengthSpec(0.0, 20.0), QStringLiteral("surfaceOffset"),
                                  tr("Edit surface offset"), [](Contact& c, double v) { c.surfaceOffset = v; });
    normalTilt_ = contactField(
        tr("Normal tilt"), {QStringLiteral("°"), degPerRad, 2, -180.0, 180.0, SliderScale::Linear, -45.0, 45.0, 0.5},
        QStringLiteral("normalTilt"), tr("Edit normal tilt"), [](Contact& c, double v) { c.normalTilt = v; });
    kappaObject_ = contactField(tr("κ_o (object)"), curvatureSpec(), QStringLiteral("kappaObject"), tr("Edit κ_o"),
                                [](Contact& c, double v) {
                                    c.kappaObject = v; // set by hand: stops following (editContactCommand)
                                });
    kappaFromOutline_ = new KappaFromOutlineBox(document_, this);
    addRow(QString(), kappaFromOutline_);
    kappaFinger_ = contactField(tr("κ_f (link)"), curvatureSpec(), QStringLiteral("kappaFinger"), tr("Edit κ_f"),
                                [](Contact& c, double v) { c.kappaFinger = v; });
    stiffnessX_ =
        contactField(tr("S_p x"), logSpec(QStringLiteral("N/m"), 1.0, 1e6, 10.0, 2), QStringLiteral("stiffnessX"),
                     tr("Edit S_p"), [](Contact& c, double v) { c.surfaceStiffness(0, 0) = v; });
    stiffnessY_ =
        contactField(tr("S_p y"), logSpec(QStringLiteral("N/m"), 1.0, 1e6, 10.0, 2), QStringLiteral("stiffnessY"),
                     tr("Edit S_p"), [](Contact& c, double v) { c.surfaceStiffness(1, 1) = v; });
    stiffnessZeta_ =
        contactField(tr("S_p ζ"), logSpec(QStringLiteral("Nm/rad"), 1e-3, 1e3, 0.1, 4), QStringLiteral("stiffnessZeta"),
                     tr("Edit S_p"), [](Contact& c, double v) { c.surfaceStiffness(2, 2) = v; });
    // Rigid axes: one row of ticks under the three stiffnesses, each one undo step.
    auto* rigidRow = new QWidget(this);
    auto* rigidLayout = new QHBoxLayout(rigidRow);
    rigidLayout->setContentsMargins(0, 0, 0, 0);
    static constexpr const char* rigidNames[3] = {"rigidX", "rigidY", "rigidZeta"};
    const QString rigidLabels[3] = {tr("x"), tr("y"), tr("ζ")};
    for (int a = 0; a < 3; ++a) {
        rigid_[a] = new QCheckBox(rigidLabels[a], rigidRow);
        rigid_[a]->setObjectName(QString::fromLatin1(rigidNames[a]));
        rigidLayout->addWidget(rigid_[a]);
        connect(rigid_[a], &QCheckBox::clicked, this, [this, a](bool on) { setRigid(a, on); });
    }
    rigidLayout->addStretch(1);
    rigidRow->setToolTip(tr("A rigid axis does not deform at all: the analysis treats it as a constraint, exactly "
                            "(the classic rigid contact is all three, sliding). Unticked, the axis becomes a stiff "
                            "spring of 1e6 N/m (10 Nm/rad for ζ) to edit."));
    addRow(tr("Rigid"), rigidRow);
    normalForce_ = contactField(tr("Normal force"), logSpec(QStringLiteral("N"), 0.01, 100.0, 0.1, 3),
                                QStringLiteral("normalForce"), tr("Edit normal force"),
                                [](Contact& c, double v) { c.normalForce = v; });
    friction_ =
        contactField(tr("Friction μ"), FieldSpec{QString(), 1.0, 3, 0.0, 100.0, SliderScale::Linear, 0.0, 2.0, 0.05},
                     QStringLiteral("friction"), tr("Edit friction"), [](Contact& c, double v) { c.friction = v; });
    friction_->setToolTip(tr("The Coulomb friction coefficient of the pair of surfaces (0: frictionless). It decides "
                             "force closure and the grasp quality, and how much tangential force a rolling or "
                             "sticking contact holds before it slips."));
    model_ = new QComboBox(this);
    wheelOnlyWhenFocused(model_);
    model_->setObjectName(QStringLiteral("contactModel"));
    model_->addItems({tr("Sliding (frictionless)"), tr("Rolling (no slip)"), tr("Sticking")});
    model_->setToolTip(tr("How the surfaces move against each other: sliding is the paper's frictionless model; a "
                          "rolling contact rolls without slipping; a sticking one keeps its contact points together "
                          "and its tangential spring carries the shear. Rolling and sticking hold by friction."));
    addRow(tr("Contact model"), model_);
    connect(model_, &QComboBox::activated, this, [this](int index) {
        if (!document_->isValidRef(target_) || target_.kind != RefKind::Contact) {
            return;
        }
        const Contact before = document_->contact(target_);
        Contact c = before;
        static constexpr ContactModel models[3] = {ContactModel::Sliding, ContactModel::Rolling,
                                                   ContactModel::Sticking};
        c.model = models[std::clamp(index, 0, 2)];
        // One step that stays valid: a sliding contact carries no tangential force, and rolling or
        // sticking needs some friction to hold by.
        if (c.model == ContactModel::Sliding) {
            c.tangentialForce = 0.0;
        } else if (!(c.friction > 0.0)) {
            c.friction = 0.5;
        }
        if (c == before) {
            return;
        }
        if (accept(validateContact(c, contactPath(target_.finger, target_.joint, target_.contact)), nullptr)) {
            document_->undoStack()->push(
                editContactCommand(document_, target_, before, c, 0, tr("Change contact model")).release());
        }
    });
    tangentialForce_ = contactField(
        tr("Tangential force"), FieldSpec{QStringLiteral("N"), 1.0, 4, -1e6, 1e6, SliderScale::Linear, -5.0, 5.0, 0.05},
        QStringLiteral("tangentialForce"), tr("Edit tangential force"),
        [](Contact& c, double v) { c.tangentialForce = v; });
    tangentialForce_->setToolTip(tr("f_t: the friction force the link applies along its surface (rolling and sticking "
                                    "contacts only). The contact slips when |f_t| exceeds μ times the normal force."));

    // The off-diagonal entries of S_p, kept symmetric.
    advanced_ = new QGroupBox(tr("Full S_p matrix (off-diagonal)"), this);
    advanced_->setCheckable(true);
    advanced_->setChecked(false);
    auto* advancedBody = new QWidget(advanced_);
    auto* advancedForm = new QFormLayout(advancedBody);
    advancedForm->setContentsMargins(0, 0, 0, 0);
    advancedForm->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    auto* advancedLayout = new QVBoxLayout(advanced_);
    advancedLayout->addWidget(advancedBody);
    advancedBody->setVisible(false);
    connect(advanced_, &QGroupBox::toggled, advancedBody, &QWidget::setVisible);
    auto offDiagonal = [&](const QString& label, const QString& unit, int r, int k, const QString& name) {
        auto* field = new ValueField({unit, 1.0, 4, -1e9, 1e9, SliderScale::None, 0.0, 1.0, 1.0}, advancedBody);
        field->setObjectName(name);
        advancedForm->addRow(label, field);
        connect(field, &ValueField::edited, this, [this, field, r, k](double v) {
            edit(
                field, tr("Edit S_p"),
                [r, k](Contact& c, double x) {
                    c.surfaceStiffness(r, k) = x;
                    c.surfaceStiffness(k, r) = x;
                },
                v);
        });
        return field;
    };
    stiffnessXY_ = offDiagonal(tr("S_p xy"), QStringLiteral("N/m"), 0, 1, QStringLiteral("stiffnessXY"));
    stiffnessXZeta_ = offDiagonal(tr("S_p xζ"), QStringLiteral("N/rad"), 0, 2, QStringLiteral("stiffnessXZeta"));
    stiffnessYZeta_ = offDiagonal(tr("S_p yζ"), QStringLiteral("N/rad"), 1, 2, QStringLiteral("stiffnessYZeta"));
    outerLayout()->addWidget(advanced_);
    outerLayout()->addStretch(1);
}

void ContactPage::setRigid(int axis, bool on)
{
    if (!document_->isValidRef(target_) || target_.kind != RefKind::Contact) {
        return;
    }
    const Contact before = document_->contact(target_);
    Contact c = before;
    c.rigid[static_cast<std::size_t>(axis)] = on;
    // One step that stays valid: a rigid axis has no stiffness and no coupling; one made a spring
    // again starts stiff.
    c.surfaceStiffness.row(axis).setZero();
    c.surfaceStiffness.col(axis).setZero();
    if (!on) {
        c.surfaceStiffness(axis, axis) = axis == 2 ? 10.0 : 1e6;
    }
    if (c == before) {
        return;
    }
    if (accept(validateContact(c, contactPath(target_.finger, target_.joint, target_.contact)), nullptr)) {
        document_->undoStack()->push(editContactCommand(document_, target_, before, c, 0,
                                                        on ? tr("Make surface rigid") : tr("Make surface elastic"))
                                         .release());
    } else {
        refresh(); // the tick back as the document has it
    }
}

ValueField* ContactPage::contactField(const QString& label, const FieldSpec& spec, const QString& name,
                                      const QString& what, std::function<void(Contact&, double)> apply)
{
    ValueField* field = addField(label, spec, name);
    connect(field, &ValueField::edited, this, [this, field, what, apply](double v) { edit(field, what, apply, v); });
    return field;
}

void ContactPage::edit(ValueField* field, const QString& what, const std::function<void(Contact&, double)>& apply,
                       double value)
{
    if (!document_->isValidRef(target_) || target_.kind != RefKind::Contact) {
        return;
    }
    const Contact before = document_->contact(target_);
    Contact after = before;
    apply(after, value);
    if (!accept(validateContact(after, contactPath(target_.finger, target_.joint, target_.contact)), field)) {
        return;
    }
    document_->undoStack()->push(editContactCommand(document_, target_, before, after, serial(), what).release());
}

void ContactPage::refresh()
{
    if (!document_->isValidRef(target_) || target_.kind != RefKind::Contact) {
        return;
    }
    const Contact& c = document_->contact(target_);
    position_->setValue(c.position);
    {
        const QSignalBlocker block(side_);
        side_->setCurrentIndex(c.side == Side::Left ? 0 : 1);
    }
    surfaceOffset_->setValue(c.surfaceOffset);
    normalTilt_->setValue(c.normalTilt);
    kappaObject_->setValue(c.kappaObject);
    kappaFromOutline_->setTarget(target_);
    kappaFinger_->setValue(c.kappaFinger);
    ValueField* const stiffness[3] = {stiffnessX_, stiffnessY_, stiffnessZeta_};
    for (int a = 0; a < 3; ++a) {
        const bool rigid = c.rigid[static_cast<std::size_t>(a)];
        stiffness[a]->setFixedText(rigid ? tr("rigid") : QString());
        stiffness[a]->setValue(c.surfaceStiffness(a, a));
        const QSignalBlocker block(rigid_[a]);
        rigid_[a]->setChecked(rigid);
    }
    // An actuated finger's normal force is derived from its tendon and springs: shown, not edited.
    const bool derived = forcesFromActuation(document_->grasp().fingers[static_cast<std::size_t>(target_.finger)]);
    std::optional<Grasp> computed;
    const Grasp& actual = graspWithActualForces(document_->grasp(), computed);
    const Finger& af = actual.fingers[static_cast<std::size_t>(target_.finger)];
    normalForce_->setValue(target_.joint < 0 ? af.baseContacts[static_cast<std::size_t>(target_.contact)].normalForce
                                             : af.joints[static_cast<std::size_t>(target_.joint)]
                                                   .link.contacts[static_cast<std::size_t>(target_.contact)]
                                                   .normalForce);
    normalForce_->setEnabled(!derived);
    normalForce_->setToolTip(derived ? tr("Derived: the finger's tendon and return springs set this force "
                                          "(J^T f = r t - K_q (q - q_rest))")
                                     : QString());
    friction_->setValue(c.friction);
    {
        const QSignalBlocker block(model_);
        model_->setCurrentIndex(c.model == ContactModel::Sliding ? 0 : c.model == ContactModel::Rolling ? 1 : 2);
    }
    tangentialForce_->setValue(c.tangentialForce);
    tangentialForce_->setEnabled(c.model != ContactModel::Sliding);
    stiffnessXY_->setValue(c.surfaceStiffness(0, 1));
    stiffnessXZeta_->setValue(c.surfaceStiffness(0, 2));
    stiffnessYZeta_->setValue(c.surfaceStiffness(1, 2));
}

} // namespace prehensile::widgets
