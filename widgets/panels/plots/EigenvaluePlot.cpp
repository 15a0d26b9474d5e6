#include "panels/plots/EigenvaluePlot.h"

#include "document/GraspDocument.h"
#include "panels/ShownRefresh.h"
#include "panels/plots/PlotExport.h"
#include "presentation/AnalysisFormat.h"

#include <QCheckBox>
#include <QVBoxLayout>
#include <cmath>
#include <qcustomplot.h>

namespace prehensile::widgets {

EigenvaluePlot::EigenvaluePlot(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), plot_(new QCustomPlot(this)), log_(new QCheckBox(tr("Log scale"), this))
{
    // Replots paint with the rest of the window (update, not repaint): an immediate repaint
    // flushed the whole window in the middle of an edit and painted the canvas twice a move.
    plot_->setPlottingHint(QCP::phImmediateRefresh, false);
    setObjectName(QStringLiteral("eigenvaluePlot"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(plot_, 1);
    layout->addWidget(log_);
    PlotExport::style(plot_);
    // Translational eigenvalues (N/m) on the left axis, rotational ones (Nm/rad) on the right:
    // on one axis lambda_1 of the paper's grasp (0.0064 Nm/rad beside 620 N/m) was a flat line.
    for (int axis = 0; axis < 2; ++axis) {
        QCPAxis* value = axis == 0 ? plot_->yAxis : plot_->yAxis2;
        for (int sign = 0; sign < 2; ++sign) {
            auto* b = new QCPBars(plot_->xAxis, value);
            b->setName(sign == 0 ? tr("λ > 0") : tr("λ < 0"));
            b->setBrush(sign == 0 ? (axis == 0 ? QColor(0x3b, 0x82, 0xd6) : QColor(0x2b, 0xa0, 0x8c))
                                  : QColor(0xe0, 0x4a, 0x4a));
            b->setPen(QPen(sign == 0 ? (axis == 0 ? QColor(0x1f, 0x4e, 0x8c) : QColor(0x1a, 0x6b, 0x5e))
                                     : QColor(0x9c, 0x1f, 0x1f)));
            b->setWidth(0.55);
            bars_[axis][sign] = b;
        }
    }
    plot_->yAxis->setLabel(tr("translation λ (N/m)"));
    plot_->yAxis2->setLabel(tr("rotation λ (Nm/rad)"));
    plot_->yAxis2->setVisible(true);
    plot_->yAxis2->setTickLabels(true);
    plot_->xAxis->setRange(0.4, 3.6);
    plot_->plotLayout()->insertRow(0);
    plot_->plotLayout()->addElement(
        0, 0, new QCPTextElement(plot_, tr("Eigenvalues λ₁ ≤ λ₂ ≤ λ₃"), QFont(font().family(), 10, QFont::Bold)));
    // Logarithmic by default, both axes over the same decades: three eigenvalues of very different
    // sizes draw bars whose heights show their ratio (on linear axes each axis's largest bar filled
    // the plot, so 0.006 Nm/rad stood as tall as 3000 N/m). A negative one is a red bar of |λ|.
    log_->setToolTip(tr("Bars of |λ| on a logarithmic scale, both axes over the same decades (red: λ < 0); "
                        "unticked, each axis is linear from its own bars"));
    connect(log_, &QCheckBox::toggled, this, &EigenvaluePlot::setLogScale);
    log_->setChecked(true);
    // Refreshed while shown only: behind a dock tab it does no work per drag move.
    auto* shown = new ShownRefresh(this, [this] { refresh(); });
    connect(document_, &GraspDocument::analysisChanged, shown, &ShownRefresh::request);
    refresh();
}

void EigenvaluePlot::setLogScale(bool log)
{
    if (log_->isChecked() != log) {
        log_->setChecked(log);
        return;
    }
    for (QCPAxis* axis : {plot_->yAxis, plot_->yAxis2}) {
        axis->setScaleType(log ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
        if (log) {
            axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
            axis->setNumberFormat(QStringLiteral("eb"));
            axis->setNumberPrecision(0);
        } else {
            axis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
            axis->setNumberFormat(QStringLiteral("g"));
            axis->setNumberPrecision(4);
        }
    }
    // Labelled with the scale: a log bar's height is |λ|, its colour the sign.
    plot_->yAxis->setLabel(log ? tr("translation |λ| (N/m), log") : tr("translation λ (N/m)"));
    plot_->yAxis2->setLabel(log ? tr("rotation |λ| (Nm/rad), log") : tr("rotation λ (Nm/rad)"));
    refresh();
}

QCPAxis* EigenvaluePlot::axisOf(int p) const
{
    return rotational_[static_cast<std::size_t>(p)] ? plot_->yAxis2 : plot_->yAxis;
}

void EigenvaluePlot::refresh()
{
    const Analysis& a = document_->analysis();
    const bool log = log_->isChecked();
    QVector<double> x[2][2];
    QVector<double> y[2][2];
    QSharedPointer<QCPAxisTickerText> ticks(new QCPAxisTickerText);
    double lo[2] = {0.0, 0.0};
    double hi[2] = {0.0, 0.0};
    double minMagnitude[2] = {INFINITY, INFINITY};
    bool used[2] = {false, false};
    if (a.valid()) {
        for (int p = 0; p < 3; ++p) {
            const double l = a.eigenvalues(p);
            const QString unit = AnalysisFormat::eigenvalueUnit(a.eigenvectors.col(p));
            const int axis = unit == QStringLiteral("Nm/rad") ? 1 : 0;
            rotational_[static_cast<std::size_t>(p)] = axis == 1;
            if (!std::isfinite(l)) { // immobilised at first order by rigid surfaces: no bar
                ticks->addTick(p + 1, tr("λ%1\n∞ immobilised").arg(p + 1));
                continue;
            }
            const double v = log ? std::abs(l) : l;
            x[axis][l < 0 ? 1 : 0].push_back(p + 1);
            y[axis][l < 0 ? 1 : 0].push_back(v);
            lo[axis] = std::min(lo[axis], v);
            hi[axis] = std::max(hi[axis], v);
            used[axis] = true;
            if (std::abs(l) > 0) {
                minMagnitude[axis] = std::min(minMagnitude[axis], std::abs(l));
            }
            ticks->addTick(p + 1, QStringLiteral("λ%1%2\n%3 %4")
                                      .arg(p + 1)
                                      .arg(axis == 1 ? QStringLiteral(" ▸") : QString())
                                      .arg(l, 0, 'g', 4)
                                      .arg(unit));
        }
    }
    // On the log scale both axes span the same decades, from a tenth of the smallest |λ| to three
    // times the largest: a bar's height is log |λ| (SI units) whichever axis carries it.
    const double smallest = std::min(minMagnitude[0], minMagnitude[1]);
    const double bottomLog = std::isfinite(smallest) ? smallest / 10.0 : 1e-3;
    const double topLog = std::max({hi[0], hi[1], bottomLog * 10.0}) * 3.0;
    for (int axis = 0; axis < 2; ++axis) {
        QCPAxis* value = axis == 0 ? plot_->yAxis : plot_->yAxis2;
        for (int sign = 0; sign < 2; ++sign) {
            bars_[axis][sign]->setData(x[axis][sign], y[axis][sign]);
        }
        value->setVisible(used[axis]);
        double bottom = 0.0;
        if (log) {
            bottom = bottomLog;
            value->setRange(bottom, topLog);
        } else {
            // Each axis from its own bars, with 0 always in view: the sign of every eigenvalue
            // reads from its bar, whatever the other axis spans.
            const double span = std::max(hi[axis] - lo[axis], 1e-300);
            value->setRange(lo[axis] - 0.08 * span, hi[axis] + 0.12 * span);
        }
        for (int sign = 0; sign < 2; ++sign) {
            bars_[axis][sign]->setBaseValue(bottom);
        }
    }
    plot_->xAxis->setTicker(ticks);
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace prehensile::widgets
