#include "panels/plots/ModeEnergyPlot.h"

#include "document/GraspDocument.h"
#include "document/Units.h"
#include "panels/plots/PlotExport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QShowEvent>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>
#include <memory>
#include <qcustomplot.h>

namespace prehensile::widgets {

ModeEnergyPlot::ModeEnergyPlot(GraspDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), mode_(new QComboBox(this)), amplitude_(new QDoubleSpinBox(this)),
      firstOrder_(new QCheckBox(tr("first-order fingers"), this)), status_(new QLabel(this)),
      plot_(new QCustomPlot(this)), pending_(new QTimer(this))
{
    // Replots paint with the rest of the window (update, not repaint): an immediate repaint
    // flushed the whole window in the middle of an edit and painted the canvas twice a move.
    plot_->setPlottingHint(QCP::phImmediateRefresh, false);
    setObjectName(QStringLiteral("modeEnergyPlot"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* row = new QHBoxLayout;
    mode_->addItems({tr("mode 1 (weakest)"), tr("mode 2"), tr("mode 3")});
    amplitude_->setRange(0.01, 1000.0);
    amplitude_->setDecimals(2);
    amplitude_->setValue(2.0);
    amplitude_->setToolTip(tr("Largest amplitude a of eps = a v_p, in mm (v_p is a unit vector of (m, m, rad); "
                              "1 mm here is a = 0.001)"));
    row->addWidget(new QLabel(tr("Mode")));
    row->addWidget(mode_);
    row->addWidget(new QLabel(tr("±a")));
    row->addWidget(amplitude_);
    row->addStretch(1);
    layout->addLayout(row);
    layout->addWidget(firstOrder_);
    layout->addWidget(plot_, 1);
    layout->addWidget(status_);
    amplitude_->setSuffix(tr(" ×10⁻³"));
    PlotExport::style(plot_);
    QCPGraph* nonlinear = plot_->addGraph();
    nonlinear->setName(tr("U^fs(a v_p), energy minimised"));
    nonlinear->setPen(QPen(QColor(0x1c, 0x64, 0xd8), 2.4));
    QCPGraph* quadratic = plot_->addGraph();
    quadratic->setName(tr("½ λ_p a²"));
    quadratic->setPen(QPen(QColor(0xe8, 0x8a, 0x00), 1.8, Qt::DashLine));
    plot_->xAxis->setLabel(tr("amplitude a (×10⁻³; m or rad along v_p)"));
    plot_->yAxis->setLabel(tr("energy (mJ)"));
    plot_->legend->setVisible(true);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignHCenter);
    pending_->setSingleShot(true);
    pending_->setInterval(60);
    connect(pending_, &QTimer::timeout, this, &ModeEnergyPlot::recomputeInBackground);
    connect(document_, &GraspDocument::analysisChanged, pending_, qOverload<>(&QTimer::start));
    connect(mode_, &QComboBox::currentIndexChanged, this, &ModeEnergyPlot::recomputeInBackground);
    connect(amplitude_, &QDoubleSpinBox::valueChanged, pending_, qOverload<>(&QTimer::start));
    connect(firstOrder_, &QCheckBox::toggled, this, &ModeEnergyPlot::recomputeInBackground);
    stale_ = true; // computed when first shown
}

void ModeEnergyPlot::setMode(int mode)
{
    mode_->setCurrentIndex(mode);
    refresh();
}

void ModeEnergyPlot::recomputeInBackground()
{
    // The curve minimises every finger's energy at 101 amplitudes: milliseconds for the examples,
    // seconds at the file limits. It runs on one worker thread, only while the plot is shown; a
    // change while it runs asks for one more run with the design as it is then.
    pending_->stop();
    if (!isVisible()) {
        stale_ = true;
        return;
    }
    stale_ = false;
    const Analysis& a = document_->analysis();
    if (!a.valid()) {
        refresh();
        return;
    }
    if (worker_ != nullptr) {
        rerun_ = true;
        return;
    }
    ModeEnergyOptions options;
    options.firstOrder = firstOrder_->isChecked();
    auto result = std::make_shared<ModeEnergyCurve>();
    QThread* thread = QThread::create([result, grasp = document_->grasp(), analysis = a, mode = mode_->currentIndex(),
                                       amplitude = amplitude_->value() / 1000.0, options] {
        try {
            *result = modeEnergyCurve(grasp, analysis, mode, amplitude, 101, options);
        } catch (const std::exception& e) {
            *result = {};
            result->message = e.what();
        }
    });
    worker_ = thread;
    connect(thread, &QThread::finished, this, [this, thread, result] {
        thread->deleteLater();
        worker_ = nullptr;
        if (rerun_) {
            rerun_ = false;
            recomputeInBackground();
            return;
        }
        display(*result);
    });
    thread->start(QThread::LowPriority);
}

void ModeEnergyPlot::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (stale_) {
        pending_->start();
    }
}

ModeEnergyPlot::~ModeEnergyPlot()
{
    if (worker_ != nullptr) {
        disconnect(worker_, nullptr, this, nullptr);
        worker_->wait();
    }
}

void ModeEnergyPlot::refresh()
{
    pending_->stop();
    const Analysis& a = document_->analysis();
    plot_->graph(0)->setName(firstOrder_->isChecked() ? tr("U^fs(a v_p), fingers at first order")
                                                      : tr("U^fs(a v_p), energy minimised"));
    if (!a.valid()) {
        curve_ = {};
        status_->setText(tr("No analysis."));
        plot_->graph(0)->data()->clear();
        plot_->graph(1)->data()->clear();
        plot_->replot();
        return;
    }
    ModeEnergyOptions options;
    options.firstOrder = firstOrder_->isChecked();
    const double amplitude = amplitude_->value() / 1000.0;
    ModeEnergyCurve curve;
    try {
        curve = modeEnergyCurve(document_->grasp(), a, mode_->currentIndex(), amplitude, 101, options);
    } catch (const std::exception& e) {
        curve = {};
        curve.message = e.what();
    }
    display(curve);
}

void ModeEnergyPlot::display(const ModeEnergyCurve& curve)
{
    curve_ = curve;
    plot_->graph(0)->setName(firstOrder_->isChecked() ? tr("U^fs(a v_p), fingers at first order")
                                                      : tr("U^fs(a v_p), energy minimised"));
    QVector<double> x, u, q;
    for (const ModeEnergyPoint& p : curve_.points) {
        x.push_back(p.amplitude * 1000.0);
        u.push_back(p.energy * 1000.0);
        q.push_back(p.quadratic * 1000.0);
    }
    plot_->graph(0)->setData(x, u, true);
    plot_->graph(1)->setData(x, q, true);
    plot_->rescaleAxes();
    plot_->xAxis->scaleRange(1.04);
    plot_->yAxis->scaleRange(1.12);
    plot_->plotLayout()->setRowSpacing(0);
    if (!curve_.ok) {
        status_->setText(QStringLiteral("<span style='color:#c62828'>%1</span>")
                             .arg(QString::fromStdString(curve_.message).toHtmlEscaped()));
    } else {
        const Eigen::Vector3d& v = curve_.eigenvector;
        status_->setText(tr("λ%1 = %2; v = (%3, %4, %5)")
                             .arg(curve_.mode + 1)
                             .arg(curve_.eigenvalue, 0, 'g', 5)
                             .arg(v.x(), 0, 'f', 3)
                             .arg(v.y(), 0, 'f', 3)
                             .arg(v.z(), 0, 'f', 3));
    }
    plot_->replot();
}

} // namespace prehensile::widgets
