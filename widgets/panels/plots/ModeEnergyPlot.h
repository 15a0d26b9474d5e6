#pragma once

#include "mechanics/ModeEnergyCurve.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QTimer;

namespace prehensile::widgets {

class GraspDocument;

/// Energy along one eigenmode (modeEnergyCurve): U^fs(a v_p) with (alpha, beta) minimised, or
/// following at first order, against the quadratic 1/2 lambda_p a^2 of the linear analysis.
class ModeEnergyPlot : public QWidget {
    Q_OBJECT
public:
    explicit ModeEnergyPlot(GraspDocument* document, QWidget* parent = nullptr);
    ~ModeEnergyPlot() override;

    QCustomPlot* plot() const { return plot_; }
    /// Recomputes now, on this thread (design changes schedule recomputeInBackground instead).
    void refresh();
    /// Recomputes on a worker thread while the plot is shown; marks the curve stale otherwise.
    void recomputeInBackground();
    const ModeEnergyCurve& curve() const { return curve_; }
    void setMode(int mode);

protected:
    void showEvent(QShowEvent* event) override;

private:
    void display(const ModeEnergyCurve& curve);

    GraspDocument* document_;
    QComboBox* mode_;
    QDoubleSpinBox* amplitude_;
    QCheckBox* firstOrder_;
    QLabel* status_;
    QCustomPlot* plot_;
    QTimer* pending_;
    ModeEnergyCurve curve_;
    QThread* worker_ = nullptr;
    bool rerun_ = false;
    bool stale_ = false;
};

} // namespace prehensile::widgets
