#pragma once

#include "design/StabilityMap.h"

#include <QWidget>

class QComboBox;
class QCPColorMap;
class QCPColorScale;
class QCPCurve;
class QCPGraph;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QMouseEvent;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;

namespace prehensile::widgets {

class GraspDocument;
class ParameterPathBox;
class MapRunner;

/// A stability map (docs/design.md): a quantity over the grid of two parameters as a colour map,
/// the zero contour of lambda_min drawn, the current design marked. Hovering shows the value
/// under the cursor; a click moves the design there (one undo step). The map runs on worker
/// threads with a progress bar and Cancel, and reruns when the design stops changing.
class MapPlot : public QWidget {
    Q_OBJECT
public:
    explicit MapPlot(GraspDocument* document, QWidget* parent = nullptr);
    ~MapPlot() override;

    QCustomPlot* plot() const { return plot_; }
    void setMap(const QString& xPath, double xFrom, double xTo, const QString& yPath, double yFrom, double yTo,
                int steps, MapQuantity quantity);
    void run();
    void cancel();
    MapRunner* runner() const { return runner_; }
    const StabilityMap& result() const { return result_; }
    /// What the status line says of the point under the plot coordinates (x, y); empty off the map.
    QString describe(double x, double y) const;
    /// Moves the design to (x, y): both parameters set, one undo step. False when the grasp
    /// refuses the values (the status line says why).
    bool moveDesignTo(double x, double y);

private:
    void fillPaths();
    void show(const StabilityMap& map);
    void hover(QMouseEvent* event);
    void click(QMouseEvent* event);

    GraspDocument* document_;
    ParameterPathBox* xPath_;
    ParameterPathBox* yPath_;
    QDoubleSpinBox* xFrom_;
    QDoubleSpinBox* xTo_;
    QDoubleSpinBox* yFrom_;
    QDoubleSpinBox* yTo_;
    QSpinBox* steps_;
    QComboBox* quantity_;
    QPushButton* run_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* status_;
    QCustomPlot* plot_;
    QCPColorMap* colours_;
    QCPColorScale* scale_;
    QCPCurve* contour_;
    QCPGraph* current_;
    MapRunner* runner_;
    QTimer* rerun_;
    QTimer* poll_;
    StabilityMap result_;
    QPoint pressed_;
    bool pathsChosen_ = false; ///< the user (or setMap) chose the paths: a refill keeps them
};

} // namespace prehensile::widgets
