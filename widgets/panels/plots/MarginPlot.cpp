#include "panels/plots/MarginPlot.h"

#include "document/GraspDocument.h"
#include "model/PartPath.h"
#include "panels/ShownRefresh.h"
#include "panels/plots/FullMarginRunner.h"
#include "panels/plots/PlotExport.h"
#include "quality/LoadMargin.h"

#include <QVBoxLayout>
#include <cmath>
#include <numbers>
#include <qcustomplot.h>

namespace prehensile::widgets {

MarginPlot::MarginPlot(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), runner_(FullMarginRunner::of(document)), plot_(new QCustomPlot(this))
{
    plot_->setPlottingHint(QCP::phImmediateRefresh, false);
    setObjectName(QStringLiteral("marginPlot"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(plot_, 1);
    PlotExport::style(plot_);
    curve_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    curve_->setName(tr("linear model"));
    curve_->setPen(QPen(QColor(0x3b, 0x82, 0xd6), 1.5, Qt::DashLine));
    fullCurve_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    fullCurve_->setName(tr("full model"));
    fullCurve_->setPen(QPen(QColor(0xe0, 0x8a, 0x1e), 2.0));
    fullCurve_->setBrush(QColor(0xe0, 0x8a, 0x1e, 50));
    weakest_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    weakest_->setName(tr("weakest"));
    weakest_->setPen(QPen(QColor(0xe0, 0x4a, 0x4a), 2.0));
    weakest_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0xe0, 0x4a, 0x4a), 7.0));
    weakest_->removeFromLegend();
    plot_->legend->setVisible(true);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    plot_->xAxis->setLabel(tr("force x (N, base frame)"));
    plot_->yAxis->setLabel(tr("force y (N)"));
    plot_->plotLayout()->insertRow(0);
    title_ = new QCPTextElement(plot_, QString(), QFont(font().family(), 9, QFont::Bold));
    plot_->plotLayout()->addElement(0, 0, title_);
    // Equal scales on both axes, so the curve's shape is the margin's, whatever the plot's size.
    connect(plot_, &QCustomPlot::afterLayout, this, &MarginPlot::fitEqualScales);
    auto* shown = new ShownRefresh(this, [this] { refresh(); });
    connect(document_, &GraspDocument::analysisChanged, shown, &ShownRefresh::request);
    connect(runner_, &FullMarginRunner::resultChanged, shown, &ShownRefresh::request);
    refresh();
}

void MarginPlot::fitEqualScales()
{
    const QRect area = plot_->axisRect()->rect();
    const double w = std::max(area.width(), 1);
    const double h = std::max(area.height(), 1);
    const double rx = w >= h ? halfSpan_ * w / h : halfSpan_;
    const double ry = w >= h ? halfSpan_ : halfSpan_ * h / w;
    if (plot_->xAxis->range() == QCPRange(-rx, rx) && plot_->yAxis->range() == QCPRange(-ry, ry)) {
        return;
    }
    plot_->xAxis->setRange(-rx, rx);
    plot_->yAxis->setRange(-ry, ry);
    // The ticks of this replot were laid out for the old ranges: once more, with these.
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

QString MarginPlot::titleText() const
{
    return title_->text();
}

int MarginPlot::pointCount() const
{
    return curve_->dataCount();
}

int MarginPlot::fullPointCount() const
{
    return fullCurve_->dataCount();
}

namespace {

/// A closed polar curve through margin (cos t, sin t) of every direction, broken where a margin is
/// not finite; returns the largest finite margin.
template <class Directions, class Margin> double setPolar(QCPCurve* curve, const Directions& directions, Margin margin)
{
    QVector<double> t;
    QVector<double> x;
    QVector<double> y;
    double reach = 0.0;
    for (const auto& d : directions) {
        const double r = margin(d);
        t.push_back(static_cast<double>(t.size()));
        if (!std::isfinite(r)) { // a direction nothing limits breaks the curve
            x.push_back(std::nan(""));
            y.push_back(std::nan(""));
            continue;
        }
        x.push_back(r * std::cos(d.angle));
        y.push_back(r * std::sin(d.angle));
        reach = std::max(reach, r);
    }
    if (!x.isEmpty() && std::isfinite(x.front())) { // close the curve
        t.push_back(static_cast<double>(t.size()));
        x.push_back(x.front());
        y.push_back(y.front());
    }
    curve->setData(t, x, y);
    return reach;
}

QString amount(double value, double scale, const QString& unit)
{
    return std::isfinite(value) ? QString::number(value * scale, 'g', 3) + QStringLiteral(" ") + unit
                                : MarginPlot::tr("unbounded");
}

} // namespace

void MarginPlot::refresh()
{
    const LoadMargin& m = runner_->linear();
    const bool linearShown = runner_->state() != FullMarginRunner::State::None && m.ok;
    double reach = 0.0;
    if (linearShown) {
        reach = setPolar(curve_, m.forces, [](const MarginDirection& d) { return d.margin; });
    } else {
        curve_->data()->clear();
    }
    const bool fullShown = runner_->state() == FullMarginRunner::State::Current && runner_->result().ok;
    const FullLoadMargin& full = runner_->result();
    if (fullShown) {
        // A direction nothing ended up to the search limit is drawn at the limit: it holds that far.
        reach =
            std::max(reach, setPolar(fullCurve_, full.forces, [](const FullMarginDirection& d) { return d.margin; }));
    } else {
        fullCurve_->data()->clear();
    }
    QVector<double> wx;
    QVector<double> wy;
    if (fullShown) {
        wx << 0.0 << full.weakest.margin * std::cos(full.weakest.angle);
        wy << 0.0 << full.weakest.margin * std::sin(full.weakest.angle);
    }
    weakest_->setData(QVector<double>{0.0, 1.0}.mid(0, wx.size()), wx, wy);
    // Short lines: the title's width is the plot's minimum width, and the dock's.
    const QString linear = linearShown ? tr("linear %1 towards %2°")
                                             .arg(amount(m.weakest.margin, 1.0, QStringLiteral("N")))
                                             .arg(m.weakest.angle * 180.0 / std::numbers::pi, 0, 'f', 0)
                                       : QString();
    if (!linearShown) {
        title_->setText(tr("Load margin: none\n(the grasp is %1)")
                            .arg(QString::fromUtf8(verdictName(document_->analysis().verdict))));
    } else if (runner_->state() == FullMarginRunner::State::Computing) {
        title_->setText(tr("Load margin: computing the full model…\n%1").arg(linear));
    } else if (!full.ok) {
        title_->setText(tr("Load margin: full model not available\n%1").arg(linear));
    } else {
        const FullMarginDirection& w = full.weakest;
        const QString weakest = w.end == FullMarginEnd::NotReached
                                    ? tr("over %1").arg(amount(w.margin, 1.0, QStringLiteral("N")))
                                    : amount(w.margin, 1.0, QStringLiteral("N"));
        const auto moment = [](const FullMarginDirection& d) {
            return d.end == FullMarginEnd::NotReached ? tr("over %1").arg(amount(d.margin, 1e3, QStringLiteral("N·mm")))
                                                      : amount(d.margin, 1e3, QStringLiteral("N·mm"));
        };
        title_->setText(tr("Load margin %1 towards %2° (full model: %3)\nmoments %4 ⟲, %5 ⟳ · %6")
                            .arg(weakest)
                            .arg(w.angle * 180.0 / std::numbers::pi, 0, 'f', 0)
                            .arg(QString::fromUtf8(fullMarginEndName(w.end)))
                            .arg(moment(full.counterClockwise))
                            .arg(moment(full.clockwise))
                            .arg(linear));
    }
    halfSpan_ = reach > 0.0 ? 1.12 * reach : 1.0;
    fitEqualScales();
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace prehensile::widgets
