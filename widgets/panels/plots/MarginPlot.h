#pragma once

#include <QWidget>

class QCustomPlot;
class QCPCurve;
class QCPGraph;
class QCPTextElement;

namespace prehensile::widgets {

class GraspDocument;

/// The load margin as a polar curve: for each force direction in the base frame, the largest
/// extra force on the object before the first contact lets go (linear model, loadMargin), drawn as
/// the point margin (cos t, sin t) in newtons; the weakest direction marked by a ray, the moment
/// margins in the title. Directions no contact limits are left out of the curve.
class MarginPlot : public QWidget {
    Q_OBJECT
public:
    explicit MarginPlot(GraspDocument* document, QWidget* parent = nullptr);

    QCustomPlot* plot() const { return plot_; }
    /// The title line (tests read it).
    QString titleText() const;
    /// Points drawn on the curve.
    int pointCount() const;

private:
    void refresh();
    void fitEqualScales();

    GraspDocument* document_;
    QCustomPlot* plot_;
    QCPCurve* curve_;
    QCPCurve* weakest_;
    QCPTextElement* title_;
    double halfSpan_ = 1.0; ///< N: the largest finite margin and a margin around it
};

} // namespace prehensile::widgets
