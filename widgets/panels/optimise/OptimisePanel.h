#pragma once

#include "design/Optimise.h"
#include "model/Grasp.h"

#include <QWidget>
#include <optional>

class QCheckBox;
class QComboBox;
class QCPGraph;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace prehensile::widgets {

class GraspDocument;
class ParameterPathBox;
class OptimiseRunner;

/// The Optimise dock (docs/design.md, "Optimisation"): the parameters with their bounds (added
/// from the list, from the part selected on the canvas, or from the sensitivity table), the
/// objective, the method and the constraints; Run on a worker thread with the objective plotted
/// per evaluation as it goes, Cancel; the best design shown beside the current one, value by
/// value, and Apply as one undo step. A design edited during the run is not overwritten: Apply
/// needs a run of the design as it is.
class OptimisePanel : public QWidget {
    Q_OBJECT
public:
    explicit OptimisePanel(GraspDocument* document, QWidget* parent = nullptr);
    ~OptimisePanel() override;

    /// Adds a row for the parameter at `path` with bounds around its value (half to twice it, or
    /// those given); false (status says why) when the grasp has no such parameter or it is listed.
    bool addParameter(const QString& path, std::optional<std::pair<double, double>> bounds = std::nullopt);
    /// Adds the parameters of the part selected on the canvas: a contact's curvature kappa_f and
    /// its normal force, a link's joint stiffness, a finger's base position. False when nothing
    /// is selected.
    bool addSelection();
    int parameterCount() const;
    QString parameterPath(int row) const;
    void setBounds(int row, double lower, double upper);
    void clearParameters();

    void setObjective(DesignObjective objective);
    void setMethod(OptimiserMethod method);
    void setRebalance(bool on);
    void setMinimumForce(std::optional<double> newtons);
    /// Every option at once (a script's): the objective, method, steps and constraints shown in
    /// the panel, and the evaluations and outline-following it keeps.
    void setOptions(const OptimiseOptions& options);

    /// Starts a run on a worker thread; false (the status says why) when the input is refused.
    bool run();
    void cancel();
    /// Replaces the design with the best one found: one undo step. False when there is none to
    /// apply (no run, infeasible, cancelled, or the design changed since the run).
    bool apply();

    OptimiseRunner* runner() const { return runner_; }
    const std::optional<OptimiseResult>& result() const { return result_; }
    QCustomPlot* plot() const { return plot_; }
    QTableWidget* table() const { return table_; }
    QString statusText() const;

signals:
    void status(const QString& message);
    /// The design to draw beside the current one: the best feasible one of the last run while it
    /// can be applied; nothing otherwise (no run, applied, infeasible, the design edited).
    void previewChanged(const std::optional<prehensile::Grasp>& design);

protected:
    void changeEvent(QEvent* event) override;

private:
    /// The evaluations' plot: whole-number ticks, the three graphs and their legend in a row above.
    void stylePlot();
    void fillPaths();
    void finished(const OptimiseResult& result);
    void takeEvaluations();
    void refreshCurrent();
    void setStatus(const QString& text);
    /// Enables Apply and shows the preview when the result can be applied to the design as it is.
    void updateApply();
    OptimiseOptions options() const;

    GraspDocument* document_;
    ParameterPathBox* paths_;
    QPushButton* add_;
    QPushButton* fromSelection_;
    QPushButton* remove_;
    QTableWidget* table_;
    QComboBox* objective_;
    QComboBox* method_;
    QCheckBox* rebalance_;
    QCheckBox* reclose_;
    QCheckBox* cleanLayout_;
    QCheckBox* minimumForceOn_;
    QDoubleSpinBox* minimumForce_;
    QPushButton* run_;
    QPushButton* cancel_;
    QPushButton* apply_;
    QLabel* status_;
    QCustomPlot* plot_;
    QCPGraph* feasible_;
    QCPGraph* infeasible_;
    QCPGraph* best_;
    OptimiseRunner* runner_;
    QTimer* poll_;
    std::optional<OptimiseResult> result_;
    Grasp ranOn_;            ///< the design the last run started from
    OptimiseOptions hidden_; ///< what the panel has no widget for: evaluations, outline-following
    double bestSoFar_ = 0.0;
    bool anyBest_ = false;
    bool pathChosen_ = false; ///< the user picked a path from the list: a refill keeps it
};

} // namespace prehensile::widgets
