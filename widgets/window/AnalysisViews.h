#pragma once

#include <QObject>
#include <memory>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace prehensile::widgets {

class ChecksPanel;
class EquilibriumPanel;
class GraspCanvas;
class GraspDocument;
class LayoutChecker;
class LayoutOverlay;
class ModeAnimationOverlay;
class ModeAnimator;
class DesignPreviewOverlay;
class OptimisePanel;
class PlanPanel;
class PlotsPanel;
class SensitivityOverlay;
class SensitivityTable;
class VerdictModel;
class WrenchOverlay;

/// The views that show why a grasp is (not) stable and physically possible: live layout checks
/// (Checks dock and red overlays), the residual wrench, equilibrium edits, sensitivities, plots
/// and the eigenmode animation. Creates their docks in the main window and their canvas overlays.
class AnalysisViews : public QObject {
    Q_OBJECT
public:
    AnalysisViews(QMainWindow* window, GraspDocument* document, GraspCanvas* canvas, QMenu* viewMenu);
    ~AnalysisViews() override;

    LayoutChecker* checker() const { return checker_.get(); }
    /// The shown verdict of the document over the checker's findings, for every view that shows it.
    VerdictModel* verdict() const { return verdict_.get(); }
    ChecksPanel* checksPanel() const { return checks_; }
    EquilibriumPanel* equilibriumPanel() const { return equilibrium_; }
    LayoutOverlay* layoutOverlay() const { return layoutOverlay_; }
    WrenchOverlay* wrenchOverlay() const { return wrenchOverlay_; }
    QDockWidget* checksDock() const { return checksDock_; }
    SensitivityOverlay* sensitivityOverlay() const { return sensitivityOverlay_; }
    SensitivityTable* sensitivityTable() const { return sensitivityTable_; }
    PlotsPanel* plotsPanel() const { return plots_; }
    OptimisePanel* optimisePanel() const { return optimise_; }
    DesignPreviewOverlay* previewOverlay() const { return previewOverlay_; }
    QDockWidget* optimiseDock() const { return optimiseDock_; }
    PlanPanel* planPanel() const { return plan_; }
    QDockWidget* planDock() const { return planDock_; }
    ModeAnimator* animator() const { return animator_.get(); }
    ModeAnimationOverlay* animationOverlay() const { return animationOverlay_; }

    /// Deletes the docks (the main window calls this before the document goes).
    void deleteDocks();

signals:
    void status(const QString& message);

private:
    QWidget* buildSensitivityPage();
    QDockWidget* addDock(QWidget* content, const QString& title, const QString& name, int area);

    QMainWindow* window_;
    GraspDocument* document_;
    GraspCanvas* canvas_;
    QMenu* viewMenu_;
    std::unique_ptr<LayoutChecker> checker_;
    std::unique_ptr<VerdictModel> verdict_;
    ChecksPanel* checks_ = nullptr;
    EquilibriumPanel* equilibrium_ = nullptr;
    LayoutOverlay* layoutOverlay_ = nullptr;
    WrenchOverlay* wrenchOverlay_ = nullptr;
    QDockWidget* checksDock_ = nullptr;
    std::unique_ptr<ModeAnimator> animator_;
    SensitivityOverlay* sensitivityOverlay_ = nullptr;
    ModeAnimationOverlay* animationOverlay_ = nullptr;
    SensitivityTable* sensitivityTable_ = nullptr;
    PlotsPanel* plots_ = nullptr;
    OptimisePanel* optimise_ = nullptr;
    DesignPreviewOverlay* previewOverlay_ = nullptr;
    QDockWidget* optimiseDock_ = nullptr;
    PlanPanel* plan_ = nullptr;
    QDockWidget* planDock_ = nullptr;
    QDockWidget* equilibriumDock_ = nullptr;
    QDockWidget* sensitivityDock_ = nullptr;
    QDockWidget* plotsDock_ = nullptr;
    QDockWidget* modeDock_ = nullptr;
};

} // namespace prehensile::widgets
