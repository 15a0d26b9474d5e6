#pragma once

#include "design/GraspPlanner.h"
#include "model/Grasp.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTimer;

namespace prehensile::widgets {

class GraspDocument;
class PlanRunner;

/// The grasp planner (docs/gui.md, "Plan"): the object's pose searched round its present pose
/// (x, y, theta) with the hand closed and balanced at each candidate, off the GUI thread; the ten
/// best as thumbnails. A click on one previews it dashed on the canvas; Apply takes it in one
/// undo step.
class PlanPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlanPanel(GraspDocument* document, QWidget* parent = nullptr);

    /// The options the controls set (the box in m and rad).
    PlanOptions options() const;
    void setCandidates(int count);
    /// Starts a plan of the document's grasp; false (with the reason on the status line) when
    /// the options are refused.
    bool plan();
    void cancel();
    /// Takes the chosen candidate into the document (one undo step); false when there is none
    /// or the grasp changed since the plan.
    bool apply();
    /// Chooses the k-th best (from 0), as a click on its thumbnail does.
    void choose(int k);
    /// Waits for a running plan to finish and its result to be shown (tests).
    void waitForPlan();
    int thumbnailCount() const;
    QString statusText() const;

signals:
    void status(const QString& message);
    /// The candidate to draw dashed over the design, or none.
    void previewChanged(const std::optional<prehensile::Grasp>& design);

private:
    void finished(const PlanResult& result);
    void updateApply();
    void setStatus(const QString& text);

    GraspDocument* document_;
    QComboBox* objective_;
    QSpinBox* candidates_;
    QDoubleSpinBox* halfX_;
    QDoubleSpinBox* halfY_;
    QDoubleSpinBox* halfTheta_;
    QPushButton* run_;
    QPushButton* cancel_;
    QPushButton* apply_;
    QListWidget* thumbnails_;
    QLabel* status_;
    PlanRunner* runner_;
    QTimer* poll_;
    std::optional<PlanResult> result_;
    Grasp ranOn_;
    int chosen_ = -1;
};

} // namespace prehensile::widgets
