#pragma once

#include <QWidget>

class QCustomPlot;
class QCPCurve;
class QCPGraph;
class QCPTextElement;

namespace prehensile::widgets {

class FullMarginRunner;
class GraspDocument;

/// The load margin as two polar curves: for each force direction in the base frame, the largest
/// extra force on the object for which the full energy keeps a stable equilibrium with every
/// contact pressing (full model, FullMarginRunner, 36 directions and more near the weakest), and
/// the largest before the first contact lets go in the linear model (loadMargin, 360 directions),
/// each drawn as the points margin (cos t, sin t) in newtons; the full model's weakest direction
/// marked by a ray, the figures in the title. Directions nothing limits are left out of a curve.
/// While the full model is computing its curve is empty and the title says so.
class MarginPlot : public QWidget {
    Q_OBJECT
public:
    explicit MarginPlot(GraspDocument* document, QWidget* parent = nullptr);

    QCustomPlot* plot() const { return plot_; }
    /// The title line (tests read it).
    QString titleText() const;
    /// Points drawn on the linear model's curve.
    int pointCount() const;
    /// Points drawn on the full model's curve (0 while it is computing).
    int fullPointCount() const;

private:
    void refresh();
    void fitEqualScales();

    GraspDocument* document_;
    FullMarginRunner* runner_;
    QCustomPlot* plot_;
    QCPCurve* curve_;
    QCPCurve* fullCurve_;
    QCPCurve* weakest_;
    QCPTextElement* title_;
    double halfSpan_ = 1.0; ///< N: the largest finite margin and a margin around it
};

} // namespace prehensile::widgets
