#include "panels/plots/MapPlot.h"

#include "commands/ReplaceGraspCommand.h"
#include "document/GraspDocument.h"
#include "geometry/OutlineContacts.h"
#include "mechanics/ParameterPath.h"
#include "mechanics/SensitivityRanking.h"
#include "model/Validation.h"
#include "panels/ParameterPathBox.h"
#include "panels/plots/MapRunner.h"
#include "panels/plots/PlotExport.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <qcustomplot.h>

namespace prehensile::widgets {

namespace {

QDoubleSpinBox* rangeBox(QWidget* parent, double value)
{
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(-1e9, 1e9);
    s->setDecimals(6);
    s->setMinimumWidth(80); // not the width of -1e9 with six decimals: the field scrolls
    s->setValue(value);
    return s;
}

ParameterPathBox* pathBox(QWidget* parent, const QString& name)
{
    auto* c = new ParameterPathBox(parent);
    c->setObjectName(name);
    c->setMinimumContentsLength(20);
    return c;
}

} // namespace

MapPlot::MapPlot(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), xPath_(pathBox(this, QStringLiteral("mapXPath"))),
      yPath_(pathBox(this, QStringLiteral("mapYPath"))), xFrom_(rangeBox(this, 0.0)), xTo_(rangeBox(this, 300.0)),
      yFrom_(rangeBox(this, 0.0)), yTo_(rangeBox(this, 300.0)), steps_(new QSpinBox(this)),
      quantity_(new QComboBox(this)), run_(new QPushButton(tr("Map"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)), progress_(new QProgressBar(this)), status_(new QLabel(this)),
      plot_(new QCustomPlot(this)), runner_(new MapRunner(this)), rerun_(new QTimer(this)), poll_(new QTimer(this))
{
    plot_->setPlottingHint(QCP::phImmediateRefresh, false);
    setObjectName(QStringLiteral("mapPlot"));
    steps_->setObjectName(QStringLiteral("mapSteps"));
    quantity_->setObjectName(QStringLiteral("mapQuantity"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* grid = new QGridLayout;
    steps_->setRange(2, maxMapSteps);
    steps_->setValue(60);
    steps_->setToolTip(tr("Steps along each axis"));
    quantity_->addItem(tr("λ_min"), static_cast<int>(MapQuantity::LambdaMin));
    quantity_->addItem(tr("λ₂"), static_cast<int>(MapQuantity::Lambda2));
    quantity_->addItem(tr("λ₃"), static_cast<int>(MapQuantity::Lambda3));
    quantity_->addItem(tr("Load margin (linear model)"), static_cast<int>(MapQuantity::LoadMargin));
    quantity_->addItem(tr("ε L1"), static_cast<int>(MapQuantity::EpsilonL1));
    quantity_->addItem(tr("Valid"), static_cast<int>(MapQuantity::Valid));
    // Three short rows, as the sweep's, so the Plots dock keeps its height in the right-hand
    // column (370 px wide at 1280 x 800): each parameter with its range on one row.
    for (ParameterPathBox* box : {xPath_, yPath_}) {
        box->setMinimumContentsLength(10);
    }
    for (QDoubleSpinBox* box : {xFrom_, xTo_, yFrom_, yTo_}) {
        box->setMinimumWidth(64);
        box->setDecimals(4); // 0.1 mm in metres, 1e-4 1/m: what a map's grid resolves
    }
    grid->addWidget(new QLabel(tr("x")), 0, 0);
    grid->addWidget(xPath_, 0, 1);
    grid->addWidget(xFrom_, 0, 2);
    grid->addWidget(new QLabel(tr("to")), 0, 3);
    grid->addWidget(xTo_, 0, 4);
    grid->addWidget(new QLabel(tr("y")), 1, 0);
    grid->addWidget(yPath_, 1, 1);
    grid->addWidget(yFrom_, 1, 2);
    grid->addWidget(new QLabel(tr("to")), 1, 3);
    grid->addWidget(yTo_, 1, 4);
    auto* row = new QHBoxLayout;
    row->addWidget(quantity_);
    row->addWidget(new QLabel(tr("steps")));
    row->addWidget(steps_);
    row->addWidget(run_);
    row->addWidget(cancel_);
    grid->addLayout(row, 2, 0, 1, 5);
    grid->setColumnStretch(1, 3);
    grid->setColumnStretch(2, 1);
    grid->setColumnStretch(4, 1);
    layout->addLayout(grid);
    progress_->setTextVisible(false);
    progress_->setFixedHeight(6);
    progress_->setVisible(false);
    layout->addWidget(progress_);
    // One line that never widens the dock: a long value reads whole in its tooltip.
    status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    layout->addWidget(status_);
    layout->addWidget(plot_, 1);
    cancel_->setEnabled(false);

    PlotExport::style(plot_);
    colours_ = new QCPColorMap(plot_->xAxis, plot_->yAxis);
    scale_ = new QCPColorScale(plot_);
    plot_->plotLayout()->addElement(0, 1, scale_);
    scale_->setType(QCPAxis::atRight);
    colours_->setColorScale(scale_);
    colours_->setInterpolate(false);
    auto* margins = new QCPMarginGroup(plot_);
    plot_->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
    scale_->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
    contour_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    contour_->setPen(QPen(QColor(0x20, 0x20, 0x20), 2.0));
    contour_->setName(tr("λ_min = 0"));
    current_ = plot_->addGraph();
    current_->setLineStyle(QCPGraph::lsNone);
    current_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QColor(0x20, 0x20, 0x20), 12));
    current_->setName(tr("current design"));
    // Nothing is drawn before the first map.
    colours_->setVisible(false);
    scale_->setVisible(false);

    rerun_->setSingleShot(true);
    rerun_->setInterval(300);
    poll_->setInterval(100);
    connect(rerun_, &QTimer::timeout, this, &MapPlot::run);
    connect(poll_, &QTimer::timeout, this, [this] {
        progress_->setMaximum(std::max(1, runner_->rows()));
        progress_->setValue(runner_->rowsDone());
    });
    connect(run_, &QPushButton::clicked, this, &MapPlot::run);
    connect(cancel_, &QPushButton::clicked, this, &MapPlot::cancel);
    connect(runner_, &MapRunner::finished, this, &MapPlot::show);
    connect(runner_, &MapRunner::runningChanged, this, [this](bool running) {
        cancel_->setEnabled(running);
        progress_->setVisible(running);
        if (running) {
            progress_->setValue(0);
            poll_->start();
            status_->setText(tr("mapping…"));
        } else {
            poll_->stop();
        }
    });
    plot_->setMouseTracking(true); // mouseMove without a button held: the hover read-out
    connect(plot_, &QCustomPlot::mouseMove, this, &MapPlot::hover);
    connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) { pressed_ = e->pos(); });
    connect(plot_, &QCustomPlot::mouseRelease, this, &MapPlot::click);
    connect(document_, &GraspDocument::structureChanged, this, &MapPlot::fillPaths);
    // The list of differentiated parameters comes with the first analysis.
    connect(document_, &GraspDocument::analysisChanged, this, [this] {
        if (xPath_->count() <= 3) {
            fillPaths();
        }
    });
    for (ParameterPathBox* box : {xPath_, yPath_}) {
        connect(box, &QComboBox::activated, this, [this] { pathsChosen_ = true; });
    }
    connect(document_, &GraspDocument::graspChanged, this, [this] {
        if (result_.ok) {
            rerun_->start(); // the design changed: map again once the edits pause
        }
    });
    fillPaths();
}

MapPlot::~MapPlot() = default;

void MapPlot::fillPaths()
{
    QStringList paths;
    for (const Sensitivity& s : document_->analysis().sensitivities) {
        paths << QString::fromStdString(parameterPath(s));
    }
    paths << QStringLiteral("object.pose.x") << QStringLiteral("object.pose.y") << QStringLiteral("object.pose.theta");
    // The curvatures of the object first: the map a designer asks for first.
    std::stable_sort(paths.begin(), paths.end(), [](const QString& a, const QString& b) {
        return a.endsWith(QLatin1String("kappa_o")) && !b.endsWith(QLatin1String("kappa_o"));
    });
    paths.removeDuplicates();
    for (ParameterPathBox* box : {xPath_, yPath_}) {
        box->setPaths(paths, document_->grasp(), pathsChosen_); // by their words, the path in the tooltip
    }
    if (!pathsChosen_ && paths.size() > 1) { // until chosen: the first two, by default two kappa_o
        xPath_->setCurrentIndex(0);
        yPath_->setCurrentIndex(1);
    }
}

void MapPlot::setMap(const QString& xPath, double xFrom, double xTo, const QString& yPath, double yFrom, double yTo,
                     int steps, MapQuantity quantity)
{
    pathsChosen_ = true;
    xPath_->setPath(xPath, document_->grasp());
    yPath_->setPath(yPath, document_->grasp());
    xFrom_->setValue(xFrom);
    xTo_->setValue(xTo);
    yFrom_->setValue(yFrom);
    yTo_->setValue(yTo);
    steps_->setValue(steps);
    quantity_->setCurrentIndex(quantity_->findData(static_cast<int>(quantity)));
}

void MapPlot::run()
{
    rerun_->stop();
    const MapAxis x{xPath_->path().toStdString(), xFrom_->value(), xTo_->value(), steps_->value()};
    const MapAxis y{yPath_->path().toStdString(), yFrom_->value(), yTo_->value(), steps_->value()};
    MapOptions options;
    options.quantity = static_cast<MapQuantity>(quantity_->currentData().toInt());
    options.followOutline = true; // as the editor keeps kappa_o on the outline
    runner_->start(document_->grasp(), x, y, options);
}

void MapPlot::cancel()
{
    runner_->cancel();
    status_->setText(tr("cancelled"));
}

void MapPlot::show(const StabilityMap& map)
{
    result_ = map;
    if (!map.ok) {
        status_->setText(QStringLiteral("<span style='color:#c62828'>%1</span>")
                             .arg(QString::fromStdString(map.error).toHtmlEscaped()));
        colours_->data()->clear();
        contour_->data()->clear();
        current_->data()->clear();
        plot_->replot();
        return;
    }
    colours_->setVisible(true);
    scale_->setVisible(true);
    const int nx = map.x.steps;
    const int ny = map.y.steps;
    colours_->data()->setSize(nx, ny);
    colours_->data()->setRange(QCPRange(map.x.from, map.x.to), QCPRange(map.y.from, map.y.to));
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const double v = map.values(j, i);
            // No value (NaN) or an immobilised direction (inf): a gap, which QCPColorMap leaves blank.
            colours_->data()->setCell(i, j, std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN());
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
    }
    const bool signed_ = map.quantity == MapQuantity::LambdaMin || map.quantity == MapQuantity::Lambda2 ||
                         map.quantity == MapQuantity::Lambda3;
    if (!(lo <= hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (signed_) {
        // Red below zero, blue above, white at zero: the sign is what decides. Each side spans
        // its own values (lambda_min may reach -0.3 where it is at most 0.1 above), so both
        // stay readable; zero is white wherever it falls.
        const double low = std::min(lo, 0.0);
        const double high = std::max(hi, 0.0);
        const double span = std::max(high - low, 1e-300);
        QCPColorGradient g;
        g.clearColorStops();
        const double white = (0.0 - low) / span;
        if (low < 0.0) {
            g.setColorStopAt(0.0, QColor(0xb2, 0x18, 0x2b));
        }
        g.setColorStopAt(white, QColor(0xf7, 0xf7, 0xf7));
        if (high > 0.0) {
            g.setColorStopAt(1.0, QColor(0x21, 0x66, 0xac));
        }
        colours_->setGradient(g);
        colours_->setDataRange(QCPRange(low, low + span));
    } else {
        colours_->setGradient(QCPColorGradient(QCPColorGradient::gpThermal));
        colours_->setDataRange(QCPRange(lo, hi > lo ? hi : lo + 1.0));
    }
    scale_->axis()->setLabel(QString::fromLatin1(mapQuantityName(map.quantity)));
    // The zero contour as one curve, its segments apart (a NaN point between them is a gap).
    contour_->data()->clear();
    if (signed_) {
        double t = 0.0;
        for (const ContourSegment& s : zeroContour(map)) {
            contour_->addData(t++, s.a.x(), s.a.y());
            contour_->addData(t++, s.b.x(), s.b.y());
            contour_->addData(t++, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
        }
    }
    current_->setData({map.currentX}, {map.currentY});
    plot_->xAxis->setRange(std::min(map.x.from, map.x.to), std::max(map.x.from, map.x.to));
    plot_->yAxis->setRange(std::min(map.y.from, map.y.to), std::max(map.y.from, map.y.to));
    // By their words, as the Sensitivities table names them.
    const Grasp& g = document_->grasp();
    plot_->xAxis->setLabel(QStringLiteral("%1 (%2)").arg(QString::fromStdString(parameterPathLabel(map.x.path, g)),
                                                         QString::fromStdString(map.xUnit)));
    plot_->yAxis->setLabel(QStringLiteral("%1 (%2)").arg(QString::fromStdString(parameterPathLabel(map.y.path, g)),
                                                         QString::fromStdString(map.yUnit)));
    int stable = 0;
    for (const Verdict v : map.verdicts) {
        stable += v == Verdict::Stable ? 1 : 0;
    }
    status_->setText(
        tr("%1 × %2 points, %3 stable; hover for a value, click to move the design there").arg(nx).arg(ny).arg(stable));
    plot_->replot();
}

QString MapPlot::describe(double x, double y) const
{
    const StabilityMap& m = result_;
    if (!m.ok) {
        return {};
    }
    const auto index = [](const MapAxis& a, double v) {
        return static_cast<int>(std::lround((v - a.from) / (a.to - a.from) * (a.steps - 1)));
    };
    const int i = index(m.x, x);
    const int j = index(m.y, y);
    if (i < 0 || j < 0 || i >= m.x.steps || j >= m.y.steps) {
        return {};
    }
    const double v = m.values(j, i);
    const std::size_t k =
        static_cast<std::size_t>(j) * static_cast<std::size_t>(m.x.steps) + static_cast<std::size_t>(i);
    // A step that failed before the analysis says so, rather than the verdict "degenerate".
    const MapPointFailure failure = k < m.failures.size() ? m.failures[k] : MapPointFailure::None;
    const QString verdict = failure != MapPointFailure::None ? QString::fromLatin1(mapPointFailureName(failure))
                                                             : QString::fromLatin1(verdictName(m.verdicts[k]));
    const QString value = std::isnan(v)   ? tr("none")
                          : std::isinf(v) ? tr("∞ (immobilised at first order)")
                                          : QString::number(v, 'g', 5);
    return tr("%1 = %2, %3 = %4: %5 %6 (%7)")
        .arg(QString::fromStdString(parameterPathLabel(m.x.path, document_->grasp())))
        .arg(m.x.at(i), 0, 'g', 5)
        .arg(QString::fromStdString(parameterPathLabel(m.y.path, document_->grasp())))
        .arg(m.y.at(j), 0, 'g', 5)
        .arg(QString::fromLatin1(mapQuantityName(m.quantity)), value, verdict);
}

void MapPlot::hover(QMouseEvent* event)
{
    const QString text =
        describe(plot_->xAxis->pixelToCoord(event->pos().x()), plot_->yAxis->pixelToCoord(event->pos().y()));
    if (!text.isEmpty()) {
        status_->setText(text);
        status_->setToolTip(text);
    }
}

void MapPlot::click(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || (event->pos() - pressed_).manhattanLength() > 4 || !result_.ok) {
        return;
    }
    const double x = plot_->xAxis->pixelToCoord(event->pos().x());
    const double y = plot_->yAxis->pixelToCoord(event->pos().y());
    if (!plot_->xAxis->range().contains(x) || !plot_->yAxis->range().contains(y)) {
        return;
    }
    moveDesignTo(x, y);
}

bool MapPlot::moveDesignTo(double x, double y)
{
    const Grasp before = document_->grasp();
    Grasp after = before;
    const ParameterResolution rx = resolveParameter(after, result_.x.path);
    const ParameterResolution ry = resolveParameter(after, result_.y.path);
    if (!rx.ok() || !ry.ok()) {
        status_->setText(QString::fromStdString(rx.ok() ? ry.error : rx.error));
        return false;
    }
    rx.ref.setByHand(x); // set by hand, as the map did
    ry.ref.setByHand(y);
    deriveContactGeometry(after);
    if (const std::vector<GraspProblem> problems = validateGrasp(after); !problems.empty()) {
        status_->setText(QString::fromStdString(problems.front().message));
        return false;
    }
    document_->undoStack()->push(new ReplaceGraspCommand(document_, tr("Move design on the map"), before, after));
    return true;
}

} // namespace prehensile::widgets
