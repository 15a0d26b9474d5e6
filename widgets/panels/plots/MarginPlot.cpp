#include "panels/plots/MarginPlot.h"

#include "document/GraspDocument.h"
#include "model/PartPath.h"
#include "panels/ShownRefresh.h"
#include "panels/plots/PlotExport.h"
#include "quality/LoadMargin.h"

#include <QVBoxLayout>
#include <cmath>
#include <numbers>
#include <qcustomplot.h>

namespace prehensile::widgets {

MarginPlot::MarginPlot(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), plot_(new QCustomPlot(this))
{
    plot_->setPlottingHint(QCP::phImmediateRefresh, false);
    setObjectName(QStringLiteral("marginPlot"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(plot_, 1);
    PlotExport::style(plot_);
    curve_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    curve_->setName(tr("margin"));
    curve_->setPen(QPen(QColor(0x3b, 0x82, 0xd6), 2.0));
    curve_->setBrush(QColor(0x3b, 0x82, 0xd6, 40));
    weakest_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    weakest_->setName(tr("weakest"));
    weakest_->setPen(QPen(QColor(0xe0, 0x4a, 0x4a), 2.0));
    weakest_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0xe0, 0x4a, 0x4a), 7.0));
    plot_->xAxis->setLabel(tr("force x (N, base frame)"));
    plot_->yAxis->setLabel(tr("force y (N)"));
    plot_->plotLayout()->insertRow(0);
    title_ = new QCPTextElement(plot_, QString(), QFont(font().family(), 9, QFont::Bold));
    plot_->plotLayout()->addElement(0, 0, title_);
    // Equal scales on both axes, so the curve's shape is the margin's, whatever the plot's size.
    connect(plot_, &QCustomPlot::afterLayout, this, &MarginPlot::fitEqualScales);
    auto* shown = new ShownRefresh(this, [this] { refresh(); });
    connect(document_, &GraspDocument::analysisChanged, shown, &ShownRefresh::request);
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

void MarginPlot::refresh()
{
    const Grasp& g = document_->grasp();
    const LoadMargin m = loadMargin(g, document_->analysis(), 360);
    QVector<double> t;
    QVector<double> x;
    QVector<double> y;
    double reach = 0.0;
    if (m.ok) {
        for (const MarginDirection& d : m.forces) {
            if (!std::isfinite(d.margin)) {
                // A direction no contact limits breaks the curve.
                t.push_back(static_cast<double>(t.size()));
                x.push_back(std::nan(""));
                y.push_back(std::nan(""));
                continue;
            }
            t.push_back(static_cast<double>(t.size()));
            x.push_back(d.margin * std::cos(d.angle));
            y.push_back(d.margin * std::sin(d.angle));
            reach = std::max(reach, d.margin);
        }
        if (!m.forces.empty() && std::isfinite(m.forces.front().margin)) { // close the curve
            t.push_back(static_cast<double>(t.size()));
            x.push_back(x.front());
            y.push_back(y.front());
        }
    }
    curve_->setData(t, x, y);
    QVector<double> wx;
    QVector<double> wy;
    if (m.ok && std::isfinite(m.weakest.margin)) {
        wx << 0.0 << m.weakest.margin * std::cos(m.weakest.angle);
        wy << 0.0 << m.weakest.margin * std::sin(m.weakest.angle);
    }
    weakest_->setData(QVector<double>{0.0, 1.0}.mid(0, wx.size()), wx, wy);
    const auto amount = [](double value, double scale, const QString& unit) {
        return std::isfinite(value) ? QString::number(value * scale, 'g', 3) + QStringLiteral(" ") + unit
                                    : tr("unbounded");
    };
    // Short lines: the title's width is the plot's minimum width, and the dock's.
    if (!m.ok) {
        title_->setText(tr("Load margin: none\n(the grasp is %1)")
                            .arg(QString::fromUtf8(verdictName(document_->analysis().verdict))));
    } else {
        // The contact that lets go first is on the Analysis panel's margin line.
        title_->setText(tr("Load margin (linear model): weakest %1 towards %2°\nmoments %3 ⟲, %4 ⟳")
                            .arg(amount(m.weakest.margin, 1.0, QStringLiteral("N")))
                            .arg(m.weakest.angle * 180.0 / std::numbers::pi, 0, 'f', 0)
                            .arg(amount(m.counterClockwise.margin, 1e3, QStringLiteral("N·mm")))
                            .arg(amount(m.clockwise.margin, 1e3, QStringLiteral("N·mm"))));
    }
    halfSpan_ = reach > 0.0 ? 1.12 * reach : 1.0;
    fitEqualScales();
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace prehensile::widgets
