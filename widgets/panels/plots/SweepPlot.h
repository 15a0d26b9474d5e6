#pragma once

#include "design/ParameterSweep.h"

#include "document/Units.h"

#include <QWidget>
#include <utility>

class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;

namespace prehensile::widgets {

class GraspDocument;
class ParameterPathBox;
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
    /// The sweep of `path` from `from` to `to` (SI, as the project file), shown in display units.
    void setSweep(const QString& path, double from, double to, int steps);
    /// The range a sweep of `path` starts with, SI: round the current value (half to twice it for
    /// a positive quantity; half the object's size either side for a position, 30° for an angle).
    static std::pair<double, double> defaultRange(const QString& path, const Grasp& grasp);
    /// The parameter swept, its range and the unit its fields and axis show (mm for a length).
    QString path() const;
    double from() const; ///< SI
    double to() const;   ///< SI
    QString displayUnit() const { return unit_.unit; }
    void run();
    void cancel();
    SweepRunner* runner() const { return runner_; }
    const SweepResult& result() const { return result_; }

private:
    void fillPaths();
    void show(const SweepResult& result);
    /// Shows the fields in the display unit of the chosen path; with `reset`, its default range.
    void choosePath(bool reset);

    GraspDocument* document_;
    ParameterPathBox* path_;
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
    DisplayUnit unit_;   ///< of the fields and the x axis
    QString chosenPath_; ///< the path the fields' unit and range are for
};

} // namespace prehensile::widgets
