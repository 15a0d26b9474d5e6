#pragma once

#include "mechanics/ParameterSweep.h"

#include <QWidget>

class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;

namespace prehensile::widgets {

class GraspDocument;
class SweepRunner;

/// A parameter sweep: any scalar parameter of the grasp by its project-file path over a range,
/// the three eigenvalues against it, the current value marked and the region where
/// lambda_min < 0 shaded. The sweep runs on a worker thread (cancellable) and reruns when the
/// design changes.
class SweepPlot : public QWidget {
    Q_OBJECT
public:
    explicit SweepPlot(GraspDocument* document, QWidget* parent = nullptr);
    ~SweepPlot() override;

    QCustomPlot* plot() const { return plot_; }
    void setSweep(const QString& path, double from, double to, int steps);
    void run();
    void cancel();
    SweepRunner* runner() const { return runner_; }
    const SweepResult& result() const { return result_; }

private:
    void fillPaths();
    void show(const SweepResult& result);

    GraspDocument* document_;
    QComboBox* path_;
    QDoubleSpinBox* from_;
    QDoubleSpinBox* to_;
    QSpinBox* steps_;
    QPushButton* run_;
    QPushButton* cancel_;
    QLabel* status_;
    QCustomPlot* plot_;
    SweepRunner* runner_;
    QTimer* rerun_;
    SweepResult result_;
};

} // namespace prehensile::widgets
