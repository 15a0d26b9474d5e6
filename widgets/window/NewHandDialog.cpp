#include "window/NewHandDialog.h"

#include "presentation/AnalysisFormat.h"
#include "window/NewHandPreview.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

namespace prehensile::widgets {

namespace {

/// The templates the dialog offers: a name, the hand, its fingers and phalanges.
struct TemplateChoice {
    const char* name;
    HandTemplateKind hand;
    int fingers;
    int phalanges;
};

constexpr TemplateChoice templateChoices[] = {
    {QT_TRANSLATE_NOOP("NewHandDialog", "Three fingers at 120°"), HandTemplateKind::Fingers, 3, 3},
    {QT_TRANSLATE_NOOP("NewHandDialog", "Two fingers"), HandTemplateKind::Fingers, 2, 2},
    {QT_TRANSLATE_NOOP("NewHandDialog", "Five-finger hand"), HandTemplateKind::Fingers, 5, 2},
    {QT_TRANSLATE_NOOP("NewHandDialog", "Parallel gripper"), HandTemplateKind::ParallelGripper, 2, 1},
};

QDoubleSpinBox* millimetres(QWidget* parent, double value, double lo, double hi)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(lo, hi);
    box->setDecimals(1);
    box->setSuffix(QStringLiteral(" mm"));
    box->setValue(value);
    return box;
}

} // namespace

NewHandDialog::NewHandDialog(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("New Hand"));
    setObjectName(QStringLiteral("newHandDialog"));
    template_ = new QComboBox(this);
    for (const TemplateChoice& c : templateChoices) {
        template_->addItem(tr(c.name));
    }
    fingers_ = new QSpinBox(this);
    fingers_->setRange(2, maxTemplateFingers);
    phalanges_ = new QSpinBox(this);
    phalanges_->setRange(1, GraspLimits::maxJoints);
    linkLengths_ = new QLineEdit(this);
    linkLengths_->setPlaceholderText(tr("automatic (0.85 × the object's radius)"));
    linkLengths_->setToolTip(tr("Link lengths base to tip in mm, comma-separated; the last repeats"));
    thickness_ = millimetres(this, 1000.0 * HandTemplateSpec{}.linkThickness, 0.5, 100.0);
    palmWidth_ = millimetres(this, 0.0, 0.0, 2000.0);
    palmWidth_->setSpecialValueText(tr("automatic"));
    object_ = new QComboBox(this);
    object_->addItems({tr("Disc"), tr("Ellipse"), tr("Stadium"), tr("Rounded square")});
    sizeA_ = millimetres(this, 30.0, 0.5, 1000.0);
    sizeB_ = millimetres(this, 12.5, 0.0, 1000.0);
    contactModel_ = new QComboBox(this);
    contactModel_->addItems({tr("Sliding (frictionless)"), tr("Rolling"), tr("Sticking")});
    friction_ = new QDoubleSpinBox(this);
    friction_->setRange(0.0, 5.0);
    friction_->setDecimals(2);
    friction_->setSingleStep(0.1);
    // Rolling with friction by default: a frictionless disc can never resist turning.
    contactModel_->setCurrentIndex(static_cast<int>(ContactModel::Rolling));
    friction_->setValue(0.5);
    squeeze_ = new QDoubleSpinBox(this);
    squeeze_->setRange(0.01, 1000.0);
    squeeze_->setDecimals(2);
    squeeze_->setSuffix(QStringLiteral(" N"));
    squeeze_->setValue(HandTemplateSpec{}.squeeze);

    auto* form = new QFormLayout;
    form->addRow(tr("&Template:"), template_);
    form->addRow(tr("&Fingers:"), fingers_);
    form->addRow(tr("&Phalanges per finger:"), phalanges_);
    form->addRow(tr("&Link lengths:"), linkLengths_);
    form->addRow(tr("Link &thickness:"), thickness_);
    form->addRow(tr("Palm &width:"), palmWidth_);
    form->addRow(tr("&Object:"), object_);
    form->addRow(tr("Size &A:"), sizeA_);
    form->addRow(tr("Size &B:"), sizeB_);
    form->addRow(tr("&Contact model:"), contactModel_);
    form->addRow(tr("F&riction μ:"), friction_);
    form->addRow(tr("S&queeze:"), squeeze_);

    preview_ = new NewHandPreview(this);
    verdict_ = new QLabel(this);
    verdict_->setWordWrap(true);
    verdict_->setObjectName(QStringLiteral("newHandVerdict"));
    verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* right = new QVBoxLayout;
    right->addWidget(preview_, 1);
    right->addWidget(verdict_);
    auto* columns = new QHBoxLayout;
    columns->addLayout(form);
    columns->addLayout(right, 1);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(columns);
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);

    pause_ = new QTimer(this);
    pause_->setSingleShot(true);
    pause_->setInterval(200);
    connect(pause_, &QTimer::timeout, this, &NewHandDialog::rebuild);
    connect(template_, &QComboBox::currentIndexChanged, this, &NewHandDialog::templateChosen);
    for (QSpinBox* box : {fingers_, phalanges_}) {
        connect(box, &QSpinBox::valueChanged, this, &NewHandDialog::scheduleRebuild);
    }
    for (QDoubleSpinBox* box : {thickness_, palmWidth_, sizeA_, sizeB_, friction_, squeeze_}) {
        connect(box, &QDoubleSpinBox::valueChanged, this, &NewHandDialog::scheduleRebuild);
    }
    for (QComboBox* box : {object_, contactModel_}) {
        connect(box, &QComboBox::currentIndexChanged, this, &NewHandDialog::scheduleRebuild);
    }
    connect(linkLengths_, &QLineEdit::textChanged, this, &NewHandDialog::scheduleRebuild);
    templateChosen();
    rebuild();
}

void NewHandDialog::templateChosen()
{
    const TemplateChoice& c = templateChoices[std::max(0, template_->currentIndex())];
    const bool gripper = c.hand == HandTemplateKind::ParallelGripper;
    fingers_->setValue(c.fingers);
    phalanges_->setValue(c.phalanges);
    fingers_->setEnabled(!gripper);
    phalanges_->setEnabled(!gripper);
    scheduleRebuild();
}

void NewHandDialog::scheduleRebuild()
{
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(false);
    pause_->start();
}

HandTemplateSpec NewHandDialog::spec() const
{
    HandTemplateSpec s;
    s.hand = templateChoices[std::max(0, template_->currentIndex())].hand;
    s.fingers = fingers_->value();
    s.phalanges = phalanges_->value();
    if (const std::optional<std::vector<double>> mm = parseNumberList(linkLengths_->text().toStdString())) {
        for (double v : *mm) {
            s.linkLengths.push_back(v / 1000.0);
        }
    } else if (!linkLengths_->text().trimmed().isEmpty()) {
        s.linkLengths = {0.0}; // refused by validateHandTemplate, which says so
    }
    s.linkThickness = thickness_->value() / 1000.0;
    s.palmWidth = palmWidth_->value() / 1000.0;
    s.object.kind = static_cast<TemplateObjectKind>(object_->currentIndex());
    s.object.a = sizeA_->value() / 1000.0;
    s.object.b = sizeB_->value() / 1000.0;
    s.contactModel = static_cast<ContactModel>(contactModel_->currentIndex());
    s.friction = friction_->value();
    s.squeeze = squeeze_->value();
    return s;
}

void NewHandDialog::rebuild()
{
    pause_->stop();
    const HandTemplateSpec s = spec();
    result_ = buildHandFromTemplate(s);
    preview_->setGrasp(result_.grasp);
    sizeB_->setEnabled(s.object.kind != TemplateObjectKind::Disc);
    if (result_.ok()) {
        verdict_->setText(tr("Stable and layout-valid (placement %1 of those tried). OK opens it as a new grasp.")
                              .arg(result_.tried));
    } else {
        verdict_->setText(tr("No stable, layout-valid grasp: %1")
                              .arg(AnalysisFormat::roundNumbers(QString::fromStdString(result_.error))));
    }
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(result_.ok());
}

} // namespace prehensile::widgets
