#include "panels/plots/EigenvaluePlot.h"

#include "document/GraspDocument.h"
#include "panels/AnalysisFormat.h"
#include "panels/plots/PlotExport.h"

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
    positive_ = new QCPBars(plot_->xAxis, plot_->yAxis);
    negative_ = new QCPBars(plot_->xAxis, plot_->yAxis);
    positive_->setName(tr("λ > 0"));
    negative_->setName(tr("λ < 0"));
    positive_->setBrush(QColor(0x3b, 0x82, 0xd6));
    positive_->setPen(QPen(QColor(0x1f, 0x4e, 0x8c)));
    negative_->setBrush(QColor(0xe0, 0x4a, 0x4a));
    negative_->setPen(QPen(QColor(0x9c, 0x1f, 0x1f)));
    positive_->setWidth(0.55);
    negative_->setWidth(0.55);
    plot_->xAxis->setRange(0.4, 3.6);
    plot_->yAxis->setLabel(tr("eigenvalue of H^fs"));
    plot_->plotLayout()->insertRow(0);
    plot_->plotLayout()->addElement(
        0, 0, new QCPTextElement(plot_, tr("Eigenvalues λ₁ ≤ λ₂ ≤ λ₃"), QFont(font().family(), 10, QFont::Bold)));
    connect(log_, &QCheckBox::toggled, this, &EigenvaluePlot::setLogScale);
    connect(document_, &GraspDocument::analysisChanged, this, &EigenvaluePlot::refresh);
    refresh();
}

void EigenvaluePlot::setLogScale(bool log)
{
    if (log_->isChecked() != log) {
        log_->setChecked(log);
        return;
    }
    plot_->yAxis->setScaleType(log ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
    if (log) {
        plot_->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
        plot_->yAxis->setNumberFormat(QStringLiteral("eb"));
        plot_->yAxis->setNumberPrecision(0);
    } else {
        plot_->yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
        plot_->yAxis->setNumberFormat(QStringLiteral("g"));
        plot_->yAxis->setNumberPrecision(4);
    }
    refresh();
}

void EigenvaluePlot::refresh()
{
    const Analysis& a = document_->analysis();
    const bool log = log_->isChecked();
    QVector<double> px, py, nx, ny;
    QSharedPointer<QCPAxisTickerText> ticks(new QCPAxisTickerText);
    double lo = 0.0;
    double hi = 0.0;
    double minPositive = INFINITY;
    if (a.valid()) {
        for (int p = 0; p < 3; ++p) {
            const double l = a.eigenvalues(p);
            const double v = log ? std::abs(l) : l;
            (l < 0 ? nx : px).push_back(p + 1);
            (l < 0 ? ny : py).push_back(v);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            if (std::abs(l) > 0) {
                minPositive = std::min(minPositive, std::abs(l));
            }
            ticks->addTick(p + 1, QStringLiteral("λ%1\n%2 %3")
                                      .arg(p + 1)
                                      .arg(l, 0, 'g', 4)
                                      .arg(AnalysisFormat::eigenvalueUnit(a.eigenvectors.col(p))));
        }
    }
    positive_->setData(px, py);
    negative_->setData(nx, ny);
    plot_->xAxis->setTicker(ticks);
    if (log) {
        const double bottom = std::isfinite(minPositive) ? minPositive / 10.0 : 1e-3;
        positive_->setBaseValue(bottom);
        negative_->setBaseValue(bottom);
        plot_->yAxis->setRange(bottom, std::max(hi, bottom * 10.0) * 3.0);
    } else {
        positive_->setBaseValue(0.0);
        negative_->setBaseValue(0.0);
        const double span = std::max(hi - lo, 1e-12);
        plot_->yAxis->setRange(lo - 0.08 * span, hi + 0.12 * span);
    }
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace prehensile::widgets
