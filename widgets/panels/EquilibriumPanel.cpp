#include "panels/EquilibriumPanel.h"

#include "presentation/AnalysisFormat.h"

#include "commands/BalanceForcesCommand.h"
#include "commands/ScaleInternalForceCommand.h"
#include "commands/SnapContactCommand.h"
#include "document/GraspDocument.h"
#include "document/Units.h"
#include "equilibrium/ForceBalance.h"
#include "mechanics/FirstOrderMotion.h"
#include "panels/ShownRefresh.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace prehensile::widgets {

EquilibriumPanel::EquilibriumPanel(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), wrench_(new QLabel(this)), internal_(new QLabel(this)),
      minimumForce_(new QDoubleSpinBox(this)), factor_(new QDoubleSpinBox(this)),
      balance_(new QPushButton(tr("Balance forces"), this)), scale_(new QPushButton(tr("Scale squeeze"), this)),
      snap_(new QPushButton(tr("Snap selected contact to outline"), this)), message_(new QLabel(this))
{
    setObjectName(QStringLiteral("equilibriumPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 0, 6, 6);
    auto* box = new QGroupBox(tr("Equilibrium"), this);
    auto* form = new QFormLayout(box);
    wrench_->setObjectName(QStringLiteral("residualWrench"));
    wrench_->setTextFormat(Qt::RichText);
    internal_->setObjectName(QStringLiteral("internalForces"));
    internal_->setWordWrap(true);
    form->addRow(tr("Residual G<sup>fs</sup>"), wrench_);
    form->addRow(tr("Internal forces"), internal_);

    minimumForce_->setObjectName(QStringLiteral("minimumForce"));
    minimumForce_->setRange(0.001, 1e4);
    minimumForce_->setDecimals(3);
    minimumForce_->setValue(0.1);
    minimumForce_->setSuffix(QStringLiteral(" N"));
    minimumForce_->setToolTip(tr("Every balanced normal force is at least this"));
    auto* balanceRow = new QHBoxLayout;
    balanceRow->addWidget(minimumForce_, 1);
    balanceRow->addWidget(balance_);
    form->addRow(tr("Minimum force"), balanceRow);

    factor_->setObjectName(QStringLiteral("squeezeFactor"));
    factor_->setRange(0.01, 100.0);
    factor_->setDecimals(2);
    factor_->setSingleStep(0.1);
    factor_->setValue(1.5);
    factor_->setPrefix(QStringLiteral("× "));
    factor_->setToolTip(tr("Scale the internal (squeezing) part of the forces; G^fs is unchanged"));
    auto* scaleRow = new QHBoxLayout;
    scaleRow->addWidget(factor_, 1);
    scaleRow->addWidget(scale_);
    form->addRow(tr("Squeeze"), scaleRow);
    form->addRow(snap_);
    message_->setObjectName(QStringLiteral("equilibriumMessage"));
    message_->setWordWrap(true);
    form->addRow(message_);
    layout->addWidget(box);

    balance_->setObjectName(QStringLiteral("balanceForces"));
    scale_->setObjectName(QStringLiteral("scaleInternal"));
    snap_->setObjectName(QStringLiteral("snapContact"));
    connect(balance_, &QPushButton::clicked, this, &EquilibriumPanel::balance);
    connect(scale_, &QPushButton::clicked, this, &EquilibriumPanel::scaleInternal);
    connect(snap_, &QPushButton::clicked, this, &EquilibriumPanel::snapSelected);
    // Refreshed while shown only: behind a dock tab it does no work per drag move.
    auto* shown = new ShownRefresh(this, [this] { refresh(); });
    connect(document_, &GraspDocument::analysisChanged, shown, &ShownRefresh::request);
    connect(document_, &GraspDocument::selectionChanged, this,
            [this] { snap_->setEnabled(document_->selection().kind == RefKind::Contact); });
    snap_->setEnabled(false);
    refresh();
}

QString EquilibriumPanel::message() const
{
    return message_->text();
}

void EquilibriumPanel::setMinimumForce(double newtons)
{
    minimumForce_->setValue(newtons);
}

void EquilibriumPanel::setScaleFactor(double factor)
{
    factor_->setValue(factor);
}

void EquilibriumPanel::say(const QString& text, bool error)
{
    message_->setStyleSheet(error ? QStringLiteral("color: #c62828;") : QStringLiteral("color: #2e7d32;"));
    message_->setText(text);
    emit status(text);
}

bool EquilibriumPanel::balance()
{
    QString why;
    auto command = BalanceForcesCommand::create(document_, minimumForce_->value(), &why);
    if (!command) {
        say(AnalysisFormat::roundNumbers(why), true); // the core's reason, its numbers rounded
        return false;
    }
    document_->undoStack()->push(command.release());
    say(tr("Forces balanced: G^fs = 0, every force ≥ %1 N.").arg(minimumForce_->value()), false);
    return true;
}

bool EquilibriumPanel::scaleInternal()
{
    QString why;
    auto command = ScaleInternalForceCommand::create(document_, factor_->value(), &why);
    if (!command) {
        say(why, true);
        return false;
    }
    document_->undoStack()->push(command.release());
    say(tr("Internal force scaled by %1.").arg(factor_->value()), false);
    return true;
}

bool EquilibriumPanel::snapSelected()
{
    QString why;
    auto command = SnapContactCommand::create(document_, document_->selection(), &why);
    if (!command) {
        say(why, true);
        return false;
    }
    document_->undoStack()->push(command.release());
    say(tr("Contact snapped to the outline."), false);
    return true;
}

void EquilibriumPanel::refresh()
{
    const Analysis& a = document_->analysis();
    if (!a.valid()) {
        wrench_->setText(tr("<span style='color:gray'>no analysis</span>"));
    } else {
        const QString colour =
            AnalysisFormat::verdictColour(a.inEquilibrium ? Verdict::Stable : Verdict::NotInEquilibrium).name();
        // Rounded to what the analysis resolves: rounding below it reads 0, not -8.88e-16.
        const double force = AnalysisFormat::forceResolution(a, document_->grasp());
        const double moment = force * std::max(objectSize(document_->grasp()), 1e-6) * mmPerMetre;
        wrench_->setText(QStringLiteral("<span style='color:%1'>%2, %3 N; %4 N·mm%5</span>")
                             .arg(colour, AnalysisFormat::measured(a.wrench.x(), force),
                                  AnalysisFormat::measured(a.wrench.y(), force),
                                  AnalysisFormat::measured(a.wrench.z() * mmPerMetre, moment),
                                  a.inEquilibrium ? tr(" (balanced)") : QString()));
    }
    try {
        const InternalForces in = internalForces(document_->grasp());
        internal_->setText(tr("dimension %1 (null space of W: %2, %3 contacts)")
                               .arg(in.dimension)
                               .arg(in.nullSpaceDimension)
                               .arg(in.contactCount));
        scale_->setEnabled(in.dimension > 0);
    } catch (const std::exception& e) {
        internal_->setText(QString::fromUtf8(e.what()));
        scale_->setEnabled(false);
    }
}

} // namespace prehensile::widgets
