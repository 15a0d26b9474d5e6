#include "panels/optimise/OptimisePanel.h"

#include "commands/ReplaceGraspCommand.h"
#include "design/DesignPoint.h"
#include "document/GraspDocument.h"
#include "mechanics/ParameterPath.h"
#include "mechanics/SensitivityRanking.h"
#include "model/Validation.h"
#include "panels/ParameterPathBox.h"
#include "panels/optimise/OptimiseRunner.h"
#include "panels/plots/PlotExport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>
#include <limits>
#include <qcustomplot.h>

namespace prehensile::widgets {

namespace {

enum Column { Path = 0, Lower, Upper, Now, Best, Columns };

/// A number in a cell: six significant digits (the tooltip and the file keep every digit).
QString cellNumber(double v)
{
    if (std::isnan(v)) {
        return QStringLiteral("–");
    }
    return QString::number(v, 'g', 6);
}

QDoubleSpinBox* boundBox(double value)
{
    auto* box = new QDoubleSpinBox;
    // Any double: the bounds are judged by the core's rule (optimiseInputError), as the CLI's are,
    // never narrowed here in silence.
    box->setRange(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    box->setDecimals(6);
    box->setButtonSymbols(QAbstractSpinBox::NoButtons);
    box->setValue(value);
    box->setFrame(false);
    return box;
}

} // namespace

OptimisePanel::OptimisePanel(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), paths_(new ParameterPathBox(this)), add_(new QPushButton(tr("Add"), this)),
      fromSelection_(new QPushButton(tr("From selection"), this)), remove_(new QPushButton(tr("Remove"), this)),
      table_(new QTableWidget(0, Columns, this)), objective_(new QComboBox(this)), method_(new QComboBox(this)),
      rebalance_(new QCheckBox(tr("Re-balance forces"), this)), reclose_(new QCheckBox(tr("Re-close hand"), this)),
      cleanLayout_(new QCheckBox(tr("Clean layout"), this)),
      minimumForceOn_(new QCheckBox(tr("Every normal force ≥"), this)), minimumForce_(new QDoubleSpinBox(this)),
      run_(new QPushButton(tr("Run"), this)), cancel_(new QPushButton(tr("Cancel"), this)),
      apply_(new QPushButton(tr("Apply"), this)), status_(new QLabel(this)), plot_(new QCustomPlot(this)),
      runner_(new OptimiseRunner(this)), poll_(new QTimer(this))
{
    setObjectName(QStringLiteral("optimisePanel"));
    plot_->setPlottingHint(QCP::phImmediateRefresh, false);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    paths_->setObjectName(QStringLiteral("optimisePaths"));
    paths_->setMinimumContentsLength(12);
    connect(paths_, &QComboBox::activated, this, [this] { pathChosen_ = true; });
    fromSelection_->setToolTip(tr("The parameters of the part selected on the canvas: a contact's κ_f and normal "
                                  "force, a link's joint stiffness, a finger's base position"));
    auto* pick = new QHBoxLayout;
    pick->addWidget(paths_, 1);
    pick->addWidget(add_);
    layout->addLayout(pick);
    auto* pick2 = new QHBoxLayout;
    pick2->addWidget(fromSelection_);
    pick2->addWidget(remove_);
    pick2->addStretch(1);
    layout->addLayout(pick2);

    table_->setObjectName(QStringLiteral("optimiseParameters"));
    table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Lower"), tr("Upper"), tr("Now"), tr("Best")});
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(Path, QHeaderView::Stretch);
    for (int c = Lower; c < Columns; ++c) {
        table_->horizontalHeader()->setSectionResizeMode(c, c <= Upper ? QHeaderView::Interactive
                                                                       : QHeaderView::ResizeToContents);
    }
    table_->setColumnWidth(Lower, 78);
    table_->setColumnWidth(Upper, 78);
    table_->setWordWrap(false);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setTextElideMode(Qt::ElideMiddle); // a name's start says the part, its end the value
    table_->setMinimumHeight(110);
    layout->addWidget(table_, 1);

    objective_->addItem(tr("λ_min (unit-free)"), static_cast<int>(DesignObjective::LambdaMin));
    objective_->addItem(tr("Load margin (linear model)"), static_cast<int>(DesignObjective::LoadMargin));
    objective_->addItem(tr("ε L1"), static_cast<int>(DesignObjective::EpsilonL1));
    objective_->setToolTip(tr("What is raised. λ_min of D H^fs D, D = diag(1, 1, 1/ρ): rotations as the arc "
                              "at ρ (epsilon's characteristic length), so every entry is in N/m"));
    method_->addItem(tr("MMA"), static_cast<int>(OptimiserMethod::Gradient));
    method_->addItem(tr("SLSQP"), static_cast<int>(OptimiserMethod::Slsqp));
    method_->addItem(tr("COBYLA"), static_cast<int>(OptimiserMethod::DerivativeFree));
    method_->addItem(tr("Multistart"), static_cast<int>(OptimiserMethod::Multistart));
    method_->setToolTip(tr("MMA, SLSQP: gradients (analytic for curvatures and stiffnesses). COBYLA: no "
                           "gradients, for a non-smooth objective. Multistart: several starts over the bounds"));
    auto* goal = new QHBoxLayout;
    goal->addWidget(objective_, 1);
    goal->addWidget(method_);
    layout->addLayout(goal);

    rebalance_->setToolTip(tr("Balance the normal forces at every step, so that each design is in equilibrium"));
    reclose_->setToolTip(tr("Close the fingers onto the outline at every step (the contacts stay on the object)"));
    cleanLayout_->setToolTip(tr("Only designs whose layout check finds no error: contacts on the object, no link "
                                "in it (a design that can exist)"));
    cleanLayout_->setChecked(true);
    minimumForce_->setRange(0.001, 1e6);
    minimumForce_->setDecimals(3);
    minimumForce_->setValue(0.1);
    minimumForce_->setSuffix(tr(" N"));
    minimumForce_->setEnabled(false);
    connect(minimumForceOn_, &QCheckBox::toggled, minimumForce_, &QWidget::setEnabled);
    auto* constraints = new QGridLayout;
    constraints->addWidget(rebalance_, 0, 0);
    constraints->addWidget(reclose_, 0, 1);
    constraints->addWidget(cleanLayout_, 1, 0);
    auto* force = new QHBoxLayout;
    force->addWidget(minimumForceOn_);
    force->addWidget(minimumForce_);
    constraints->addLayout(force, 1, 1);
    layout->addLayout(constraints);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    buttons->addWidget(apply_);
    layout->addLayout(buttons);
    run_->setObjectName(QStringLiteral("optimiseRun"));
    apply_->setObjectName(QStringLiteral("optimiseApply"));
    apply_->setToolTip(tr("Replace the design with the best one found (one undo step)"));
    cancel_->setEnabled(false);
    apply_->setEnabled(false);
    status_->setWordWrap(true);
    status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Minimum);
    status_->setText(tr("Add parameters, then Run."));
    layout->addWidget(status_);

    stylePlot();
    plot_->setMinimumHeight(150);
    layout->addWidget(plot_, 2);

    poll_->setInterval(100);
    connect(poll_, &QTimer::timeout, this, &OptimisePanel::takeEvaluations);
    connect(add_, &QPushButton::clicked, this, [this] { addParameter(paths_->path()); });
    connect(fromSelection_, &QPushButton::clicked, this, &OptimisePanel::addSelection);
    connect(remove_, &QPushButton::clicked, this, [this] {
        const int row = table_->currentRow();
        if (row >= 0) {
            table_->removeRow(row);
        }
    });
    connect(run_, &QPushButton::clicked, this, &OptimisePanel::run);
    connect(cancel_, &QPushButton::clicked, this, &OptimisePanel::cancel);
    connect(apply_, &QPushButton::clicked, this, &OptimisePanel::apply);
    connect(runner_, &OptimiseRunner::finished, this, &OptimisePanel::finished);
    connect(runner_, &OptimiseRunner::runningChanged, this, [this](bool running) {
        cancel_->setEnabled(running);
        run_->setEnabled(!running);
        if (running) {
            poll_->start();
        } else {
            poll_->stop();
            takeEvaluations();
        }
    });
    connect(document_, &GraspDocument::structureChanged, this, [this] {
        fillPaths();
        // Parts may have gone: a row whose path no longer resolves is dropped.
        for (int row = table_->rowCount() - 1; row >= 0; --row) {
            Grasp copy = document_->grasp();
            if (!resolveParameter(copy, parameterPath(row).toStdString()).ok()) {
                table_->removeRow(row);
            }
        }
    });
    connect(document_, &GraspDocument::graspChanged, this, [this] {
        refreshCurrent();
        updateApply(); // Apply needs a run of the design as it is now
    });
    fillPaths();
}

void OptimisePanel::stylePlot()
{
    PlotExport::style(plot_);
    plot_->xAxis->setLabel(tr("evaluation"));
    // Evaluations are counted: whole-number ticks only (never "0.5 evaluations").
    QSharedPointer<QCPAxisTickerFixed> counted(new QCPAxisTickerFixed);
    counted->setTickStep(1.0);
    counted->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    plot_->xAxis->setTicker(counted);
    plot_->yAxis->setLabel(tr("objective"));
    feasible_ = plot_->addGraph();
    feasible_->setLineStyle(QCPGraph::lsNone);
    feasible_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0x2a, 0x6f, 0xdb), 5));
    feasible_->setName(tr("meets the constraints"));
    infeasible_ = plot_->addGraph();
    infeasible_->setLineStyle(QCPGraph::lsNone);
    infeasible_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, QColor(0xc0, 0x39, 0x2b), 6));
    infeasible_->setName(tr("breaks one"));
    best_ = plot_->addGraph();
    best_->setLineStyle(QCPGraph::lsStepLeft);
    best_->setPen(QPen(QColor(0x1e, 0x8e, 0x3e), 2.0));
    best_->setName(tr("best so far"));
    // The legend in one row above the axes, where it hides no evaluation.
    plot_->legend->setVisible(true);
    plot_->plotLayout()->insertRow(0);
    plot_->plotLayout()->addElement(0, 0, plot_->legend);
    plot_->legend->setFillOrder(QCPLegend::foColumnsFirst);
    plot_->plotLayout()->setRowStretchFactor(0, 0.001);
}

OptimisePanel::~OptimisePanel() = default;

void OptimisePanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::PaletteChange) {
        PlotExport::style(plot_, palette());
        plot_->replot();
    }
    QWidget::changeEvent(event);
}

void OptimisePanel::fillPaths()
{
    QStringList paths;
    for (const std::string& p : designParameterPaths(document_->grasp())) {
        paths << QString::fromStdString(p);
    }
    // By their words; the user's choice stays, until then the first path.
    paths_->setPaths(paths, document_->grasp(), pathChosen_);
}

bool OptimisePanel::addParameter(const QString& path, std::optional<std::pair<double, double>> bounds)
{
    Grasp copy = document_->grasp();
    const ParameterResolution r = resolveParameter(copy, path.toStdString());
    if (!r.ok()) {
        setStatus(QString::fromStdString(r.error));
        return false;
    }
    for (int row = 0; row < table_->rowCount(); ++row) {
        if (parameterPath(row) == path) {
            setStatus(tr("%1 is listed already").arg(path));
            return false;
        }
    }
    const double v = r.ref.value();
    if (!bounds) {
        // Half to twice the value, or about zero by one unit of its scale.
        bounds = v > 0.0 ? std::pair{0.5 * v, 2.0 * v} : v < 0.0 ? std::pair{2.0 * v, 0.5 * v} : std::pair{-1.0, 1.0};
    }
    const int row = table_->rowCount();
    table_->insertRow(row);
    // By its words, as the Sensitivities table names it; the path in the tooltip.
    const QString label = QString::fromStdString(parameterPathLabel(path.toStdString(), document_->grasp()));
    auto* name = new QTableWidgetItem(label);
    name->setData(Qt::UserRole, path);
    name->setFlags(name->flags() & ~Qt::ItemIsEditable);
    name->setToolTip(path + QStringLiteral(" [") + QString::fromStdString(r.unit) + QStringLiteral("]"));
    table_->setItem(row, Path, name);
    table_->setCellWidget(row, Lower, boundBox(bounds->first));
    table_->setCellWidget(row, Upper, boundBox(bounds->second));
    for (int c : {Now, Best}) {
        auto* item = new QTableWidgetItem;
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        table_->setItem(row, c, item);
    }
    refreshCurrent();
    QString note;
    if (path.endsWith(QLatin1String(".normal_force")) && !rebalance_->isChecked() && !reclose_->isChecked()) {
        // A force changed alone leaves the grasp out of equilibrium: every design would be refused.
        rebalance_->setChecked(true);
        note = tr("; the forces are re-balanced at every step, so that each design is in equilibrium");
    }
    setStatus(
        tr("%1 added: %2 to %3 %4%5")
            .arg(label, cellNumber(bounds->first), cellNumber(bounds->second), QString::fromStdString(r.unit), note));
    return true;
}

bool OptimisePanel::addSelection()
{
    const GraspRef s = document_->selection();
    QStringList paths;
    switch (s.kind) {
    case RefKind::Contact: {
        const QString c = QString::fromStdString(contactPath(s.finger, s.joint, s.contact));
        paths << c + QStringLiteral(".kappa_f") << c + QStringLiteral(".normal_force");
        break;
    }
    case RefKind::Joint:
    case RefKind::LinkEnd:
        paths << QStringLiteral("fingers[%1].joints[%2].stiffness").arg(s.finger).arg(s.joint);
        break;
    case RefKind::Finger:
        paths << QStringLiteral("fingers[%1].base.x").arg(s.finger)
              << QStringLiteral("fingers[%1].base.y").arg(s.finger);
        break;
    default:
        setStatus(tr("Select a contact, a link or a finger base on the canvas first"));
        return false;
    }
    bool any = false;
    for (const QString& p : paths) {
        any = addParameter(p) || any;
    }
    return any;
}

int OptimisePanel::parameterCount() const
{
    return table_->rowCount();
}

QString OptimisePanel::parameterPath(int row) const
{
    const QTableWidgetItem* item = table_->item(row, Path);
    return item != nullptr ? item->data(Qt::UserRole).toString() : QString();
}

void OptimisePanel::setBounds(int row, double lower, double upper)
{
    static_cast<QDoubleSpinBox*>(table_->cellWidget(row, Lower))->setValue(lower);
    static_cast<QDoubleSpinBox*>(table_->cellWidget(row, Upper))->setValue(upper);
}

void OptimisePanel::clearParameters()
{
    table_->setRowCount(0);
}

void OptimisePanel::setObjective(DesignObjective objective)
{
    objective_->setCurrentIndex(objective_->findData(static_cast<int>(objective)));
}

void OptimisePanel::setMethod(OptimiserMethod method)
{
    method_->setCurrentIndex(method_->findData(static_cast<int>(method)));
}

void OptimisePanel::setRebalance(bool on)
{
    rebalance_->setChecked(on);
}

void OptimisePanel::setMinimumForce(std::optional<double> newtons)
{
    minimumForceOn_->setChecked(newtons.has_value());
    if (newtons) {
        minimumForce_->setValue(*newtons);
    }
}

void OptimisePanel::setOptions(const OptimiseOptions& options)
{
    hidden_ = options;
    setObjective(options.objective);
    setMethod(options.method);
    rebalance_->setChecked(options.steps.rebalance);
    reclose_->setChecked(options.steps.reclose);
    cleanLayout_->setChecked(options.cleanLayout);
    setMinimumForce(options.minimumNormalForce);
}

OptimiseOptions OptimisePanel::options() const
{
    OptimiseOptions o = hidden_;
    o.objective = static_cast<DesignObjective>(objective_->currentData().toInt());
    o.method = static_cast<OptimiserMethod>(method_->currentData().toInt());
    o.steps.rebalance = rebalance_->isChecked();
    o.steps.reclose = reclose_->isChecked();
    o.cleanLayout = cleanLayout_->isChecked();
    if (minimumForceOn_->isChecked()) {
        o.minimumNormalForce = minimumForce_->value();
    }
    return o;
}

bool OptimisePanel::run()
{
    std::vector<DesignParameter> parameters;
    for (int row = 0; row < table_->rowCount(); ++row) {
        parameters.push_back({parameterPath(row).toStdString(),
                              static_cast<QDoubleSpinBox*>(table_->cellWidget(row, Lower))->value(),
                              static_cast<QDoubleSpinBox*>(table_->cellWidget(row, Upper))->value()});
    }
    const OptimiseOptions o = options();
    // Bad input is said at once, not after a thread start.
    if (const std::string why = optimiseInputError(document_->grasp(), parameters, o); !why.empty()) {
        setStatus(QString::fromStdString(why));
        return false;
    }
    result_.reset();
    updateApply();
    for (QCPGraph* g : {feasible_, infeasible_, best_}) {
        g->data()->clear();
    }
    anyBest_ = false;
    for (int row = 0; row < table_->rowCount(); ++row) {
        table_->item(row, Best)->setText(QString());
    }
    plot_->replot();
    ranOn_ = document_->grasp();
    setStatus(tr("optimising…"));
    runner_->start(ranOn_, parameters, o);
    return true;
}

void OptimisePanel::cancel()
{
    if (runner_->running()) {
        runner_->cancel();
        setStatus(tr("Cancelled; nothing applied."));
    }
}

void OptimisePanel::takeEvaluations()
{
    const std::vector<OptimiseEvaluation> fresh = runner_->takeNew();
    if (fresh.empty()) {
        return;
    }
    for (const OptimiseEvaluation& e : fresh) {
        const double v = e.objective;
        if (!std::isfinite(v)) {
            continue;
        }
        (e.feasible ? feasible_ : infeasible_)->addData(e.index, v);
        if (e.feasible && (!anyBest_ || v > bestSoFar_)) {
            bestSoFar_ = v;
            anyBest_ = true;
        }
        if (anyBest_) {
            best_->addData(e.index, bestSoFar_);
        }
    }
    plot_->rescaleAxes();
    // A margin round the points, so that the first and the best do not sit on the frame.
    plot_->xAxis->scaleRange(1.08, plot_->xAxis->range().center());
    plot_->yAxis->scaleRange(1.15, plot_->yAxis->range().center());
    plot_->replot();
    if (runner_->running()) {
        setStatus(tr("optimising… %1 evaluations").arg(fresh.back().index + 1));
    }
}

void OptimisePanel::finished(const OptimiseResult& result)
{
    takeEvaluations();
    result_ = result;
    if (!result.ok) {
        setStatus(QString::fromStdString(result.error));
        return;
    }
    for (int row = 0; row < table_->rowCount() && row < result.best.values.size(); ++row) {
        const double v = result.best.values(row);
        table_->item(row, Best)->setText(cellNumber(v));
        table_->item(row, Best)->setToolTip(QString::number(v, 'g', 17));
    }
    updateApply();
    const bool ready = apply_->isEnabled();
    setStatus(QString::fromStdString(result.message) +
              (result.feasible && !ready ? tr(" The design changed during the run: run again to apply.") : QString()));
}

bool OptimisePanel::apply()
{
    if (!result_ || !result_->grasp || !result_->feasible || document_->grasp() != ranOn_) {
        return false;
    }
    const Grasp best = *result_->grasp;
    result_->grasp.reset(); // applied: nothing more to apply or preview
    document_->undoStack()->push(new ReplaceGraspCommand(document_, tr("Apply optimised design"), ranOn_, best));
    updateApply();
    setStatus(tr("Applied: %1").arg(QString::fromStdString(result_->message)));
    return true;
}

void OptimisePanel::updateApply()
{
    const bool ready = result_ && result_->feasible && result_->grasp && document_->grasp() == ranOn_;
    apply_->setEnabled(ready);
    emit previewChanged(ready ? std::optional<Grasp>(*result_->grasp) : std::nullopt);
}

void OptimisePanel::refreshCurrent()
{
    if (table_->rowCount() == 0) {
        return; // nothing listed: no copy of the grasp on every drag move
    }
    // One copy to resolve the paths in (resolveParameter reads through a mutable grasp).
    Grasp copy = document_->grasp();
    for (int row = 0; row < table_->rowCount(); ++row) {
        const ParameterResolution r = resolveParameter(copy, parameterPath(row).toStdString());
        if (r.ok() && table_->item(row, Now) != nullptr) {
            table_->item(row, Now)->setText(cellNumber(r.ref.value()));
            table_->item(row, Now)->setToolTip(QString::number(r.ref.value(), 'g', 17));
        }
    }
}

void OptimisePanel::setStatus(const QString& text)
{
    status_->setText(text);
    emit status(text);
}

QString OptimisePanel::statusText() const
{
    return status_->text();
}

} // namespace prehensile::widgets
