#include "panels/plots/SweepPlot.h"

#include "document/GraspDocument.h"
#include "mechanics/FirstOrderMotion.h"
#include "mechanics/ParameterPath.h"
#include "mechanics/SensitivityRanking.h"
#include "panels/ParameterPathBox.h"
#include "panels/plots/PlotExport.h"
#include "panels/plots/SweepRunner.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <qcustomplot.h>

namespace prehensile::widgets {

namespace {

const QColor eigenColours[3] = {QColor(0xd6, 0x2b, 0x2b), QColor(0x1c, 0x64, 0xd8), QColor(0x2e, 0x9e, 0x5b)};

} // namespace

SweepPlot::SweepPlot(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), path_(new ParameterPathBox(this)), from_(new QDoubleSpinBox(this)),
      to_(new QDoubleSpinBox(this)), steps_(new QSpinBox(this)), run_(new QPushButton(tr("Sweep"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)), status_(new QLabel(this)), plot_(new QCustomPlot(this)),
      runner_(new SweepRunner(this)), rerun_(new QTimer(this))
{
    // Replots paint with the rest of the window (update, not repaint): an immediate repaint
    // flushed the whole window in the middle of an edit and painted the canvas twice a move.
    plot_->setPlottingHint(QCP::phImmediateRefresh, false);
    setObjectName(QStringLiteral("sweepPlot"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* grid = new QGridLayout;
    path_->setObjectName(QStringLiteral("sweepPath"));
    path_->setMinimumContentsLength(24);
    for (QDoubleSpinBox* s : {from_, to_}) {
        s->setRange(-1e9, 1e9);
        s->setDecimals(6);
        s->setMinimumWidth(90); // not the width of -1e9 with six decimals: the field scrolls
    }
    steps_->setRange(2, 100000);
    steps_->setValue(201);
    // Three short rows, so the panel fits the right-hand column (370 px at 1280 x 800).
    grid->addWidget(new QLabel(tr("Parameter")), 0, 0);
    grid->addWidget(path_, 0, 1, 1, 3);
    grid->addWidget(new QLabel(tr("from")), 1, 0);
    grid->addWidget(from_, 1, 1);
    grid->addWidget(new QLabel(tr("to")), 1, 2);
    grid->addWidget(to_, 1, 3);
    grid->addWidget(new QLabel(tr("steps")), 2, 0);
    grid->addWidget(steps_, 2, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    grid->addLayout(buttons, 2, 2, 1, 2);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    layout->addLayout(grid);
    layout->addWidget(status_);
    layout->addWidget(plot_, 1);
    cancel_->setEnabled(false);
    status_->setWordWrap(true);

    PlotExport::style(plot_);
    // lambda_1 on the right axis with its own range (0 in view), lambda_2 and lambda_3 on the left:
    // on one axis the paper's lambda_1 (0.0064 Nm/rad beside 620 N/m) was a flat line at zero.
    for (int p = 0; p < 3; ++p) {
        QCPGraph* g = plot_->addGraph(plot_->xAxis, p == 0 ? plot_->yAxis2 : plot_->yAxis);
        g->setName(p == 0 ? tr("λ₁ (right axis)") : tr("λ%1").arg(p + 1));
        g->setPen(QPen(eigenColours[p], p == 0 ? 2.4 : 1.6));
    }
    plot_->yAxis->setLabel(tr("λ₂, λ₃"));
    plot_->yAxis2->setLabel(tr("λ₁ (weakest)"));
    plot_->yAxis2->setVisible(true);
    plot_->yAxis2->setTickLabels(true);
    plot_->legend->setVisible(true);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

    rerun_->setSingleShot(true);
    rerun_->setInterval(150);
    connect(rerun_, &QTimer::timeout, this, &SweepPlot::run);
    connect(run_, &QPushButton::clicked, this, &SweepPlot::run);
    connect(cancel_, &QPushButton::clicked, this, &SweepPlot::cancel);
    connect(runner_, &SweepRunner::finished, this, &SweepPlot::show);
    connect(runner_, &SweepRunner::runningChanged, this, [this](bool running) {
        cancel_->setEnabled(running);
        if (running) {
            status_->setText(tr("sweeping…"));
        }
    });
    // A parameter chosen starts from a range round its value, in the unit the editor shows it in.
    connect(path_, &QComboBox::activated, this, [this] { choosePath(true); });
    connect(path_->lineEdit(), &QLineEdit::editingFinished, this, [this] { choosePath(true); });
    connect(document_, &GraspDocument::structureChanged, this, &SweepPlot::fillPaths);
    connect(document_, &GraspDocument::graspChanged, this, [this] {
        if (!result_.points.empty()) {
            rerun_->start(); // the design changed: sweep again once the edits pause
        }
    });
    fillPaths();
    choosePath(true);
}

SweepPlot::~SweepPlot() = default;

std::pair<double, double> SweepPlot::defaultRange(const QString& path, const Grasp& grasp)
{
    Grasp copy = grasp;
    const ParameterResolution r = resolveParameter(copy, path.toStdString());
    if (!r.ok() || !std::isfinite(r.ref.value())) {
        return {0.0, 1.0};
    }
    const double v = r.ref.value();
    if (r.unit == "m") { // a position or a length: half the object's size either side (at least 1 mm)
        const double half = std::max({0.5 * std::abs(v), 0.5 * objectSize(grasp), 1e-3});
        return {v - half, v + half};
    }
    if (r.unit == "rad") {
        return {v - std::numbers::pi / 6.0, v + std::numbers::pi / 6.0};
    }
    // Half to twice the value, as the optimiser's bounds; about zero by one unit.
    return v > 0.0 ? std::pair{0.5 * v, 2.0 * v} : v < 0.0 ? std::pair{2.0 * v, 0.5 * v} : std::pair{-1.0, 1.0};
}

QString SweepPlot::path() const
{
    return path_->path();
}

double SweepPlot::from() const
{
    return from_->value() / unit_.perSi;
}

double SweepPlot::to() const
{
    return to_->value() / unit_.perSi;
}

void SweepPlot::choosePath(bool reset)
{
    if (reset && path_->path() == chosenPath_) {
        return; // the same parameter: its range as the user left it
    }
    chosenPath_ = path_->path();
    Grasp copy = document_->grasp();
    const ParameterResolution r = resolveParameter(copy, path_->path().toStdString());
    const double from = this->from();
    const double to = this->to();
    unit_ = displayUnitOf(r.ok() ? r.unit : std::string());
    const std::pair<double, double> range =
        reset ? defaultRange(path_->path(), document_->grasp()) : std::pair{from, to};
    for (QDoubleSpinBox* box : {from_, to_}) {
        box->setSuffix(unit_.unit.isEmpty() || unit_.unit == QStringLiteral("1") ? QString()
                                                                                 : QStringLiteral(" ") + unit_.unit);
    }
    from_->setValue(range.first * unit_.perSi);
    to_->setValue(range.second * unit_.perSi);
}

void SweepPlot::fillPaths()
{
    const Analysis& a = document_->analysis();
    QStringList paths;
    for (const Sensitivity& s : a.sensitivities) {
        paths << QString::fromStdString(parameterPath(s));
    }
    paths << QStringLiteral("object.pose.x") << QStringLiteral("object.pose.y") << QStringLiteral("object.pose.theta");
    // The outline's sizes, for the kind it has: they act through the contacts that follow it.
    switch (document_->grasp().objectShape.kind) {
    case OutlineKind::None:
        break;
    case OutlineKind::Circle:
    case OutlineKind::RoundedPolygon:
        paths << QStringLiteral("object.outline.radius");
        break;
    case OutlineKind::Ellipse:
        paths << QStringLiteral("object.outline.semi_axis_x") << QStringLiteral("object.outline.semi_axis_y");
        break;
    case OutlineKind::Stadium:
        paths << QStringLiteral("object.outline.radius") << QStringLiteral("object.outline.length");
        break;
    case OutlineKind::Path: // no single size: its segments
        break;
    }
    std::stable_sort(paths.begin(), paths.end(), [](const QString& x, const QString& y) {
        return x.endsWith(QLatin1String("kappa_o")) && !y.endsWith(QLatin1String("kappa_o"));
    });
    paths.removeDuplicates();
    path_->setPaths(paths, document_->grasp()); // by their words, the path in the tooltip
}

void SweepPlot::setSweep(const QString& path, double from, double to, int steps)
{
    path_->setPath(path, document_->grasp());
    choosePath(false);
    from_->setValue(from * unit_.perSi);
    to_->setValue(to * unit_.perSi);
    steps_->setValue(steps);
}

void SweepPlot::run()
{
    rerun_->stop();
    runner_->start(document_->grasp(), path_->path().toStdString(), from(), to(), steps_->value());
}

void SweepPlot::cancel()
{
    runner_->cancel();
    status_->setText(tr("cancelled"));
}

void SweepPlot::show(const SweepResult& result)
{
    result_ = result;
    plot_->clearItems();
    if (!result.ok) {
        status_->setText(QStringLiteral("<span style='color:#c62828'>%1</span>")
                             .arg(QString::fromStdString(result.error).toHtmlEscaped()));
        for (int p = 0; p < 3; ++p) {
            plot_->graph(p)->data()->clear();
        }
        plot_->replot();
        return;
    }
    // The x axis in the fields' display unit (mm for a length), as the editor shows the value.
    const double k = unit_.perSi;
    QVector<double> x;
    QVector<double> y[3];
    double lo = 0.0; // lambda_2 and lambda_3, left axis
    double hi = 0.0;
    double lo1 = 0.0; // lambda_1, right axis
    double hi1 = 0.0;
    for (const SweepPoint& pt : result.points) {
        if (!pt.valid) {
            continue;
        }
        x.push_back(pt.value * k);
        // A direction rigid surfaces immobilise at first order has lambda = +infinity: a gap (NaN),
        // which the ranges below skip (std::min and std::max keep their first argument against NaN).
        Eigen::Vector3d l = pt.eigenvalues;
        for (int p = 0; p < 3; ++p) {
            l(p) = std::isfinite(l(p)) ? l(p) : std::numeric_limits<double>::quiet_NaN();
            y[p].push_back(l(p));
        }
        lo1 = std::min(lo1, l(0));
        hi1 = std::max(hi1, l(0));
        lo = std::min({lo, l(1), l(2)});
        hi = std::max({hi, l(1), l(2)});
    }
    for (int p = 0; p < 3; ++p) {
        plot_->graph(p)->setData(x, y[p], true);
    }
    const double x0 = std::min(from_->value(), to_->value());
    const double x1 = std::max(from_->value(), to_->value());
    plot_->xAxis->setRange(x0, x1 > x0 ? x1 : x0 + 1.0);
    const double span = std::max(hi - lo, 1e-300);
    plot_->yAxis->setRange(lo - 0.06 * span, hi + 0.08 * span);
    const double span1 = std::max(hi1 - lo1, 1e-300);
    plot_->yAxis2->setRange(lo1 - 0.06 * span1, hi1 + 0.08 * span1);
    // Where lambda_1 is zero, on its own axis.
    auto* zero = new QCPItemStraightLine(plot_);
    zero->point1->setAxes(plot_->xAxis, plot_->yAxis2);
    zero->point2->setAxes(plot_->xAxis, plot_->yAxis2);
    zero->point1->setCoords(x0, 0.0);
    zero->point2->setCoords(x1 > x0 ? x1 : x0 + 1.0, 0.0);
    zero->setPen(QPen(eigenColours[0], 1.0, Qt::DashLine));
    plot_->xAxis->setLabel(QStringLiteral("%1 (%2)").arg(
        QString::fromStdString(parameterPathLabel(result.path, document_->grasp())), unit_.unit));
    // Shade where lambda_min < 0: from each run of negative points' neighbouring crossings.
    auto shade = [this](double a, double b) {
        auto* rect = new QCPItemRect(plot_);
        rect->topLeft->setTypeX(QCPItemPosition::ptPlotCoords);
        rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
        rect->bottomRight->setTypeX(QCPItemPosition::ptPlotCoords);
        rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
        rect->topLeft->setCoords(a, 0.0);
        rect->bottomRight->setCoords(b, 1.0);
        rect->setPen(Qt::NoPen);
        rect->setBrush(QColor(0xd6, 0x2b, 0x2b, 40));
        rect->setLayer(QStringLiteral("background"));
    };
    const auto& pts = result.points;
    for (std::size_t i = 0; i < pts.size();) {
        if (!(pts[i].valid && pts[i].eigenvalues(0) < 0)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < pts.size() && pts[j + 1].valid && pts[j + 1].eigenvalues(0) < 0) {
            ++j;
        }
        auto cross = [&](std::size_t a, std::size_t b) { // linear zero of lambda_1 between a and b
            const double la = pts[a].eigenvalues(0);
            const double lb = pts[b].eigenvalues(0);
            return k * (la == lb ? pts[a].value : pts[a].value + (pts[b].value - pts[a].value) * la / (la - lb));
        };
        const double start = i > 0 && pts[i - 1].valid ? cross(i - 1, i) : k * pts[i].value;
        const double end = j + 1 < pts.size() && pts[j + 1].valid ? cross(j, j + 1) : k * pts[j].value;
        shade(std::min(start, end), std::max(start, end));
        i = j + 1;
    }
    auto* current = new QCPItemStraightLine(plot_);
    current->point1->setCoords(k * result.currentValue, 0.0);
    current->point2->setCoords(k * result.currentValue, 1.0);
    current->setPen(QPen(QColor(0x33, 0x33, 0x33), 1.2, Qt::DashLine));
    auto* label = new QCPItemText(plot_);
    label->position->setTypeX(QCPItemPosition::ptPlotCoords);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    label->position->setCoords(k * result.currentValue, 0.02);
    label->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);
    label->setText(tr(" current %1 %2").arg(k * result.currentValue, 0, 'g', 4).arg(unit_.unit));
    label->setColor(QColor(0x33, 0x33, 0x33));
    QStringList crossings;
    for (const ZeroCrossing& z : result.zeroCrossings) {
        crossings << QStringLiteral("%1 %2 %3")
                         .arg(z.stabilityLost ? tr("lost at") : tr("regained at"))
                         .arg(k * z.value, 0, 'g', 5)
                         .arg(unit_.unit);
    }
    status_->setText(
        crossings.isEmpty()
            ? tr("%1 points; λ₁ keeps its sign").arg(result.points.size())
            : tr("%1 points; stability %2").arg(result.points.size()).arg(crossings.join(QStringLiteral(", "))));
    plot_->replot();
}

} // namespace prehensile::widgets
