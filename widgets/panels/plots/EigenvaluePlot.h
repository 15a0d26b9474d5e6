#pragma once

#include <QWidget>
#include <array>

class QCheckBox;
class QCustomPlot;
class QCPAxis;
class QCPBars;

namespace prehensile::widgets {

class GraspDocument;

/// The three eigenvalues of H^fs as bars (red when negative), each labelled with its value and
/// unit: translational modes (N/m) on the left axis, rotational ones (Nm/rad, marked ▸) on the
/// right, each axis ranged from its own bars with 0 in view; a logarithmic option (|lambda| on
/// log axes, negative ones still red).
class EigenvaluePlot : public QWidget {
    Q_OBJECT
public:
    explicit EigenvaluePlot(GraspDocument* document, QWidget* parent = nullptr);

    QCustomPlot* plot() const { return plot_; }
    void setLogScale(bool log);
    /// The value axis eigenvalue p (0, 1, 2) is drawn on: yAxis (N/m) or yAxis2 (Nm/rad).
    QCPAxis* axisOf(int p) const;

private:
    void refresh();

    GraspDocument* document_;
    QCustomPlot* plot_;
    QCheckBox* log_;
    QCPBars* bars_[2][2] = {}; ///< [translation, rotation][positive, negative]
    std::array<bool, 3> rotational_{};
};

} // namespace prehensile::widgets
