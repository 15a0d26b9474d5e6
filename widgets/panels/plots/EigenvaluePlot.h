#pragma once

#include <QWidget>

class QCheckBox;
class QCustomPlot;
class QCPBars;

namespace prehensile::widgets {

class GraspDocument;

/// The three eigenvalues of H^fs as bars (red when negative), each labelled with its unit, with
/// a logarithmic option (|lambda| on a log axis, negative ones still red).
class EigenvaluePlot : public QWidget {
    Q_OBJECT
public:
    explicit EigenvaluePlot(GraspDocument* document, QWidget* parent = nullptr);

    QCustomPlot* plot() const { return plot_; }
    void setLogScale(bool log);

private:
    void refresh();

    GraspDocument* document_;
    QCustomPlot* plot_;
    QCheckBox* log_;
    QCPBars* positive_;
    QCPBars* negative_;
};

} // namespace prehensile::widgets
