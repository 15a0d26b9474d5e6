#include "panels/ProfileSection.h"

#include "document/Units.h"
#include "model/Grasp.h"
#include "panels/WheelGuard.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace prehensile::widgets {

namespace {

FieldSpec lengthSpec(double lo, double hi)
{
    return {QStringLiteral("mm"), mmPerMetre, 3, -1e4, 1e4, SliderScale::Linear, lo, hi, 0.1};
}

FieldSpec logSpec(const QString& unit, double lo, double hi, double step, int decimals)
{
    return {unit, 1.0, decimals, -1e9, 1e9, SliderScale::Log, lo, hi, step};
}

constexpr ContactModel models[3] = {ContactModel::Sliding, ContactModel::Rolling, ContactModel::Sticking};

int modelIndex(ContactModel m)
{
    return m == ContactModel::Sliding ? 0 : (m == ContactModel::Rolling ? 1 : 2);
}

} // namespace

ProfileSection::ProfileSection(QWidget* page, QVBoxLayout* into, const AddField& addField, Push push, Current current)
    : QObject(page), push_(std::move(push)), current_(std::move(current))
{
    box_ = new QGroupBox(tr("Surface"), page);
    box_->setObjectName(QStringLiteral("surface"));
    auto* layout = new QVBoxLayout(box_);
    auto* chooser = new QWidget(box_);
    auto* chooserLayout = new QHBoxLayout(chooser);
    chooserLayout->setContentsMargins(0, 0, 0, 0);
    elements_ = new QComboBox(chooser);
    elements_->setObjectName(QStringLiteral("surfaceElement"));
    elements_->setToolTip(tr("The part of the link's surface to edit: its box's two long faces, or one profile "
                             "segment (a pad: a circular arc or a flat piece). Close Hand makes a contact wherever "
                             "one of them touches the object."));
    wheelOnlyWhenFocused(elements_);
    chooserLayout->addWidget(elements_, 1);
    add_ = new QPushButton(tr("Add Pad"), chooser);
    add_->setObjectName(QStringLiteral("addSegment"));
    add_->setToolTip(tr("Adds a rounded pad to the link's left face, at the middle of the link"));
    remove_ = new QPushButton(tr("Remove"), chooser);
    remove_->setObjectName(QStringLiteral("removeSegment"));
    remove_->setToolTip(tr("Removes the chosen pad; a contact on it becomes pinned where it is"));
    chooserLayout->addWidget(add_);
    chooserLayout->addWidget(remove_);
    layout->addWidget(chooser);
    connect(elements_, &QComboBox::activated, this, [this](int index) {
        setElement(index - 1);
        if (const Joint* j = current_()) {
            refresh(*j);
        }
    });
    connect(add_, &QPushButton::clicked, this, &ProfileSection::addSegment);
    connect(remove_, &QPushButton::clicked, this, &ProfileSection::removeSegment);

    // The chosen segment's shape.
    segmentFields_ = new QWidget(box_);
    auto* shape = new QFormLayout(segmentFields_);
    shape->setContentsMargins(0, 0, 0, 0);
    shape->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    side_ = new QComboBox(segmentFields_);
    side_->setObjectName(QStringLiteral("segmentSide"));
    side_->addItems({tr("Left of the link"), tr("Right of the link")});
    wheelOnlyWhenFocused(side_);
    shape->addRow(tr("Side"), side_);
    connect(side_, &QComboBox::activated, this, [this](int index) {
        edit(
            nullptr, tr("Move pad to the other side"),
            [this](Link& l, double v) {
                l.profile.at(static_cast<std::size_t>(element_)).side = v == 0.0 ? Side::Left : Side::Right;
            },
            index);
    });
    auto segmentField = [&](const QString& label, const FieldSpec& spec, const QString& name, const QString& what,
                            double ProfileSegment::*member) {
        ValueField* f = addField(label, spec, name, shape);
        connect(f, &ValueField::edited, this, [this, f, what, member](double v) {
            edit(
                f, what,
                [this, member](Link& l, double x) { l.profile.at(static_cast<std::size_t>(element_)).*member = x; }, v);
        });
        return f;
    };
    position_ = segmentField(tr("Position"), lengthSpec(0.0, 100.0), QStringLiteral("segmentPosition"), tr("Move pad"),
                             &ProfileSegment::position);
    offset_ = segmentField(tr("Surface offset"), lengthSpec(0.0, 20.0), QStringLiteral("segmentOffset"),
                           tr("Edit pad height"), &ProfileSegment::surfaceOffset);
    tilt_ = segmentField(tr("Normal tilt"),
                         {QStringLiteral("°"), degPerRad, 2, -180.0, 180.0, SliderScale::Linear, -45.0, 45.0, 0.5},
                         QStringLiteral("segmentTilt"), tr("Edit pad tilt"), &ProfileSegment::normalTilt);
    kappa_ = segmentField(tr("κ_f (pad)"),
                          {QStringLiteral("1/m"), 1.0, 2, -1e6, 1e6, SliderScale::Linear, -500.0, 1000.0, 5.0},
                          QStringLiteral("segmentKappa"), tr("Edit pad curvature"), &ProfileSegment::kappaFinger);
    halfLength_ = segmentField(tr("Half length"), lengthSpec(0.1, 30.0), QStringLiteral("segmentHalfLength"),
                               tr("Edit pad length"), &ProfileSegment::halfLength);
    halfLength_->setToolTip(tr("The arc length of the pad on each side of its midpoint (at most a quarter turn)"));
    ownMaterial_ = new QCheckBox(tr("Own material"), segmentFields_);
    ownMaterial_->setObjectName(QStringLiteral("segmentOwnMaterial"));
    ownMaterial_->setToolTip(tr("Ticked, the pad has a material of its own; unticked, it takes the link's "
                                "(the material of its box faces)"));
    shape->addRow(QString(), ownMaterial_);
    connect(ownMaterial_, &QCheckBox::clicked, this, [this](bool on) {
        const Joint* j = current_();
        if (j == nullptr || element_ < 0 || element_ >= static_cast<int>(j->link.profile.size())) {
            return;
        }
        Link l = j->link;
        auto& segment = l.profile.at(static_cast<std::size_t>(element_));
        if (on) {
            segment.material = l.surface;
        } else {
            segment.material.reset();
        }
        pushLink(l, on ? tr("Give pad its own material") : tr("Give pad the link's material"), nullptr);
    });
    layout->addWidget(segmentFields_);

    // The element's material.
    auto* materialBody = new QWidget(box_);
    auto* material = new QFormLayout(materialBody);
    material->setContentsMargins(0, 0, 0, 0);
    material->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    const QString stiffnessNames[3] = {QStringLiteral("surfaceStiffnessX"), QStringLiteral("surfaceStiffnessY"),
                                       QStringLiteral("surfaceStiffnessZeta")};
    const QString stiffnessLabels[3] = {tr("S_p x"), tr("S_p y"), tr("S_p ζ")};
    for (int a = 0; a < 3; ++a) {
        const FieldSpec spec = a == 2 ? logSpec(QStringLiteral("Nm/rad"), 1e-3, 1e3, 0.1, 4)
                                      : logSpec(QStringLiteral("N/m"), 1.0, 1e6, 10.0, 2);
        stiffness_[static_cast<std::size_t>(a)] = addField(stiffnessLabels[a], spec, stiffnessNames[a], material);
        ValueField* f = stiffness_[static_cast<std::size_t>(a)];
        connect(f, &ValueField::edited, this, [this, f, a](double v) {
            editMaterial(
                f, tr("Edit surface S_p"), [a](SurfaceMaterial& m, double x) { m.surfaceStiffness(a, a) = x; }, v);
        });
    }
    material->addRow(tr("Rigid"), buildRigidRow(materialBody));
    friction_ =
        addField(tr("Friction μ"), FieldSpec{QString(), 1.0, 3, 0.0, 100.0, SliderScale::Linear, 0.0, 2.0, 0.05},
                 QStringLiteral("surfaceFriction"), material);
    connect(friction_, &ValueField::edited, this, [this](double v) {
        editMaterial(
            friction_, tr("Edit surface friction"), [](SurfaceMaterial& m, double x) { m.friction = x; }, v);
    });
    model_ = new QComboBox(materialBody);
    model_->setObjectName(QStringLiteral("surfaceContactModel"));
    model_->addItems({tr("Sliding (frictionless)"), tr("Rolling (no slip)"), tr("Sticking")});
    wheelOnlyWhenFocused(model_);
    material->addRow(tr("Contact model"), model_);
    connect(model_, &QComboBox::activated, this, [this](int index) {
        editMaterial(
            nullptr, tr("Change surface contact model"),
            [](SurfaceMaterial& m, double i) {
                m.model = models[std::clamp(static_cast<int>(i), 0, 2)];
                // Rolling or sticking holds by friction: one step that stays valid.
                if (m.model != ContactModel::Sliding && !(m.friction > 0.0)) {
                    m.friction = 0.5;
                }
            },
            index);
    });
    layout->addWidget(materialBody);
    into->addWidget(box_);
}

QWidget* ProfileSection::buildRigidRow(QWidget* parent)
{
    auto* rigidRow = new QWidget(parent);
    auto* rigidLayout = new QHBoxLayout(rigidRow);
    rigidLayout->setContentsMargins(0, 0, 0, 0);
    const QString rigidLabels[3] = {tr("x"), tr("y"), tr("ζ")};
    const QString rigidNames[3] = {QStringLiteral("surfaceRigidX"), QStringLiteral("surfaceRigidY"),
                                   QStringLiteral("surfaceRigidZeta")};
    for (int a = 0; a < 3; ++a) {
        auto* tick = new QCheckBox(rigidLabels[a], rigidRow);
        tick->setObjectName(rigidNames[a]);
        rigid_[static_cast<std::size_t>(a)] = tick;
        rigidLayout->addWidget(tick);
        connect(tick, &QCheckBox::clicked, this, [this, a](bool on) {
            // One step that stays valid, as on the contact page: a rigid axis has no stiffness and
            // no coupling; one made a spring again starts stiff.
            editMaterial(
                nullptr, on ? tr("Make surface rigid") : tr("Make surface elastic"),
                [a, on](SurfaceMaterial& m, double) {
                    m.rigid[static_cast<std::size_t>(a)] = on;
                    m.surfaceStiffness.row(a).setZero();
                    m.surfaceStiffness.col(a).setZero();
                    if (!on) {
                        m.surfaceStiffness(a, a) = a == 2 ? 10.0 : 1e6;
                    }
                },
                0.0);
        });
    }
    rigidLayout->addStretch(1);
    return rigidRow;
}

void ProfileSection::setElement(int element)
{
    element_ = element;
}

const SurfaceMaterial& ProfileSection::shownMaterial(const Link& link, int element)
{
    if (element >= 0 && element < static_cast<int>(link.profile.size())) {
        const auto& own = link.profile[static_cast<std::size_t>(element)].material;
        if (own.has_value()) {
            return *own;
        }
    }
    return link.surface;
}

SurfaceMaterial& ProfileSection::editedMaterial(Link& link, int element)
{
    if (element >= 0 && element < static_cast<int>(link.profile.size())) {
        auto& own = link.profile[static_cast<std::size_t>(element)].material;
        if (own.has_value()) {
            return *own;
        }
    }
    return link.surface;
}

void ProfileSection::edit(ValueField* field, const QString& what, const std::function<void(Link&, double)>& apply,
                          double v)
{
    const Joint* j = current_();
    if (j == nullptr || element_ < 0 || element_ >= static_cast<int>(j->link.profile.size())) {
        return;
    }
    Link l = j->link;
    apply(l, v);
    pushLink(l, what, field);
}

void ProfileSection::editMaterial(ValueField* field, const QString& what,
                                  const std::function<void(SurfaceMaterial&, double)>& apply, double v)
{
    const Joint* j = current_();
    if (j == nullptr) {
        return;
    }
    Link l = j->link;
    apply(editedMaterial(l, element_), v);
    pushLink(l, what, field);
}

void ProfileSection::pushLink(const Link& link, const QString& what, ValueField* field)
{
    const Joint* j = current_();
    if (j == nullptr || link == j->link) {
        return;
    }
    Joint after = *j;
    after.link = link;
    push_(after, what, field);
}

void ProfileSection::addSegment()
{
    const Joint* j = current_();
    if (j == nullptr || static_cast<int>(j->link.profile.size()) >= GraspLimits::maxSegmentsPerLink) {
        return;
    }
    Link l = j->link;
    // A rounded pad standing on the left face at mid-length: radius the link's thickness (5 mm for
    // a link without one), half as long as the link is thick, within a quarter turn.
    const double radius = l.thickness > 0.0 ? l.thickness : 0.005;
    ProfileSegment s;
    s.side = Side::Left;
    s.position = 0.5 * l.length;
    s.surfaceOffset = 0.5 * l.thickness;
    s.normalTilt = 0.0;
    s.kappaFinger = 1.0 / radius;
    s.halfLength = std::min(0.5 * radius, 0.25 * std::numbers::pi * radius);
    l.profile.push_back(s);
    element_ = static_cast<int>(l.profile.size()) - 1;
    pushLink(l, tr("Add pad"), nullptr);
}

void ProfileSection::removeSegment()
{
    const Joint* j = current_();
    if (j == nullptr || element_ < 0 || element_ >= static_cast<int>(j->link.profile.size())) {
        return;
    }
    Link l = j->link;
    l.profile.erase(l.profile.begin() + element_);
    // A contact on the removed pad is pinned where it is; those on later pads keep theirs.
    for (Contact& c : l.contacts) {
        if (c.on == ContactPlace::Segment) {
            if (c.segment == element_) {
                c.on = ContactPlace::Pinned;
                c.segment = 0;
                c.arc = 0.0;
            } else if (c.segment > element_) {
                --c.segment;
            }
        }
    }
    element_ = std::min(element_, static_cast<int>(l.profile.size()) - 1);
    pushLink(l, tr("Remove pad"), nullptr);
}

void ProfileSection::showElements(const Link& link)
{
    const QSignalBlocker block(elements_);
    elements_->clear();
    elements_->addItem(tr("Box faces"));
    for (std::size_t k = 0; k < link.profile.size(); ++k) {
        const ProfileSegment& s = link.profile[k];
        const QString side = s.side == Side::Left ? tr("left") : tr("right");
        const QString shape =
            s.kappaFinger == 0.0 ? tr("flat") : tr("r %1 mm").arg(1e3 / std::abs(s.kappaFinger), 0, 'g', 3);
        elements_->addItem(
            tr("Pad %1: %2, at %3 mm, %4").arg(k + 1).arg(side).arg(s.position * mmPerMetre, 0, 'f', 1).arg(shape));
    }
    elements_->setCurrentIndex(element_ + 1);
}

void ProfileSection::refresh(const Joint& joint)
{
    const Link& link = joint.link;
    if (element_ >= static_cast<int>(link.profile.size())) {
        element_ = static_cast<int>(link.profile.size()) - 1;
    }
    showElements(link);
    const bool segment = element_ >= 0;
    segmentFields_->setVisible(segment);
    remove_->setEnabled(segment);
    add_->setEnabled(static_cast<int>(link.profile.size()) < GraspLimits::maxSegmentsPerLink);
    if (segment) {
        const ProfileSegment& s = link.profile[static_cast<std::size_t>(element_)];
        {
            const QSignalBlocker block(side_);
            side_->setCurrentIndex(s.side == Side::Left ? 0 : 1);
        }
        position_->setValue(s.position);
        offset_->setValue(s.surfaceOffset);
        tilt_->setValue(s.normalTilt);
        kappa_->setValue(s.kappaFinger);
        halfLength_->setValue(s.halfLength);
        const QSignalBlocker block(ownMaterial_);
        ownMaterial_->setChecked(s.material.has_value());
    }
    const SurfaceMaterial& m = shownMaterial(link, element_);
    const bool editable = !segment || link.profile[static_cast<std::size_t>(element_)].material.has_value();
    for (int a = 0; a < 3; ++a) {
        const auto i = static_cast<std::size_t>(a);
        stiffness_[i]->setFixedText(m.rigid[i] ? tr("rigid") : QString());
        stiffness_[i]->setValue(m.surfaceStiffness(a, a));
        stiffness_[i]->setEnabled(editable && !m.rigid[i]);
        const QSignalBlocker block(rigid_[i]);
        rigid_[i]->setChecked(m.rigid[i]);
        rigid_[i]->setEnabled(editable);
    }
    friction_->setValue(m.friction);
    friction_->setEnabled(editable);
    const QSignalBlocker block(model_);
    model_->setCurrentIndex(modelIndex(m.model));
    model_->setEnabled(editable);
}

} // namespace prehensile::widgets
