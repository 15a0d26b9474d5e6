#include "window/AnalysisViews.h"

#include "canvas/GraspCanvas.h"
#include "canvas/overlays/DesignPreviewOverlay.h"
#include "canvas/overlays/LayoutOverlay.h"
#include "canvas/overlays/ModeAnimationOverlay.h"
#include "canvas/overlays/SensitivityOverlay.h"
#include "canvas/overlays/WrenchOverlay.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "panels/ChecksPanel.h"
#include "panels/EquilibriumPanel.h"
#include "panels/ModeAnimationPanel.h"
#include "panels/SensitivityTable.h"
#include "panels/optimise/OptimisePanel.h"
#include "panels/plan/PlanPanel.h"
#include "panels/plots/PlotsPanel.h"
#include "presentation/ModeAnimator.h"
#include "presentation/VerdictModel.h"

#include <QCheckBox>
#include <QHBoxLayout>

#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>

namespace prehensile::widgets {

AnalysisViews::AnalysisViews(QMainWindow* window, GraspDocument* document, GraspCanvas* canvas, QMenu* viewMenu)
    : window_(window), document_(document), canvas_(canvas), viewMenu_(viewMenu),
      checker_(std::make_unique<LayoutChecker>(document)), verdict_(std::make_unique<VerdictModel>(document)),
      animator_(std::make_unique<ModeAnimator>(document))
{
    verdict_->setLayoutChecker(checker_.get());
    layoutOverlay_ =
        static_cast<LayoutOverlay*>(canvas_->addOverlay(std::make_unique<LayoutOverlay>(document_, checker_.get())));
    wrenchOverlay_ = static_cast<WrenchOverlay*>(canvas_->addOverlay(std::make_unique<WrenchOverlay>(document_)));
    sensitivityOverlay_ =
        static_cast<SensitivityOverlay*>(canvas_->addOverlay(std::make_unique<SensitivityOverlay>(document_)));
    animationOverlay_ = static_cast<ModeAnimationOverlay*>(
        canvas_->addOverlay(std::make_unique<ModeAnimationOverlay>(document_, animator_.get())));

    // The docks' arrangement is MainWindow::arrangeDocks (one place for the default layout).
    checks_ = new ChecksPanel(document_, checker_.get());
    checksDock_ = addDock(checks_, tr("Checks"), QStringLiteral("checksDock"), Qt::RightDockWidgetArea);
    equilibrium_ = new EquilibriumPanel(document_);
    equilibriumDock_ =
        addDock(equilibrium_, tr("Equilibrium"), QStringLiteral("equilibriumDock"), Qt::RightDockWidgetArea);
    connect(equilibrium_, &EquilibriumPanel::status, this, &AnalysisViews::status);
    sensitivityDock_ = addDock(buildSensitivityPage(), tr("Sensitivities"), QStringLiteral("sensitivityDock"),
                               Qt::RightDockWidgetArea);
    modeDock_ = addDock(new ModeAnimationPanel(document_, animator_.get()), tr("Mode Animation"),
                        QStringLiteral("modeDock"), Qt::LeftDockWidgetArea);
    plots_ = new PlotsPanel(document_);
    plotsDock_ = addDock(plots_, tr("Plots"), QStringLiteral("plotsDock"), Qt::RightDockWidgetArea);
    connect(plots_, &PlotsPanel::status, this, &AnalysisViews::status);
    optimise_ = new OptimisePanel(document_);
    optimiseDock_ = addDock(optimise_, tr("Optimise"), QStringLiteral("optimiseDock"), Qt::RightDockWidgetArea);
    connect(optimise_, &OptimisePanel::status, this, &AnalysisViews::status);
    // The best design of a run, drawn dashed over the current one until it is applied.
    previewOverlay_ = static_cast<DesignPreviewOverlay*>(canvas_->addOverlay(std::make_unique<DesignPreviewOverlay>()));
    connect(optimise_, &OptimisePanel::previewChanged, previewOverlay_,
            [this](const std::optional<Grasp>& design) { previewOverlay_->setDesign(design); });
    // The grasp planner: its chosen candidate drawn dashed the same way.
    plan_ = new PlanPanel(document_);
    planDock_ = addDock(plan_, tr("Plan"), QStringLiteral("planDock"), Qt::RightDockWidgetArea);
    connect(plan_, &PlanPanel::status, this, &AnalysisViews::status);
    connect(plan_, &PlanPanel::previewChanged, previewOverlay_,
            [this](const std::optional<Grasp>& design) { previewOverlay_->setDesign(design); });
    // "Optimise this parameter" in the sensitivity table's context menu.
    connect(sensitivityTable_, &SensitivityTable::optimiseRequested, this, [this](const QString& path) {
        optimise_->addParameter(path);
        optimiseDock_->show();
        optimiseDock_->raise();
    });
}

QWidget* AnalysisViews::buildSensitivityPage()
{
    auto* page = new QWidget;
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* row = new QHBoxLayout;
    row->setContentsMargins(6, 6, 6, 0);
    auto* all = new QCheckBox(tr("Arrows"), page);
    all->setObjectName(QStringLiteral("sensitivityArrows"));
    all->setChecked(sensitivityOverlay_->isShown());
    connect(all, &QCheckBox::toggled, sensitivityOverlay_, &CanvasOverlay::setShown);
    row->addWidget(all);
    const std::pair<SensitivityFamily, QString> families[] = {
        {SensitivityFamily::ObjectCurvature, tr("b_o")},
        {SensitivityFamily::FingerCurvature, tr("b_f")},
        {SensitivityFamily::SurfaceStiffness, tr("b_sp")},
        {SensitivityFamily::JointStiffness, tr("b_sa")},
    };
    for (const auto& [family, name] : families) {
        auto* box = new QCheckBox(name, page);
        box->setChecked(sensitivityOverlay_->familyShown(family));
        connect(box, &QCheckBox::toggled, sensitivityOverlay_,
                [this, f = family](bool on) { sensitivityOverlay_->setFamilyShown(f, on); });
        connect(all, &QCheckBox::toggled, box, &QWidget::setEnabled);
        row->addWidget(box);
    }
    row->addStretch(1);
    layout->addLayout(row);
    sensitivityTable_ = new SensitivityTable(document_);
    layout->addWidget(sensitivityTable_, 1);
    return page;
}

AnalysisViews::~AnalysisViews() = default;

void AnalysisViews::deleteDocks()
{
    animator_->stop();
    for (QDockWidget** d :
         {&checksDock_, &equilibriumDock_, &sensitivityDock_, &plotsDock_, &optimiseDock_, &planDock_, &modeDock_}) {
        delete *d;
        *d = nullptr;
    }
    checks_ = nullptr;
    equilibrium_ = nullptr;
    optimise_ = nullptr;
    plan_ = nullptr;
}

QDockWidget* AnalysisViews::addDock(QWidget* content, const QString& title, const QString& name, int area)
{
    auto* d = new QDockWidget(title, window_);
    d->setObjectName(name);
    // In a scroll area: a dock's minimum size is not its content's (the Optimise panel's 480 px
    // held the whole dock column, and the window, taller than a 800 px screen), and a content
    // that grows (a longer status line, a row more) scrolls inside the dock instead of growing it
    // under the mouse.
    auto* scroll = new QScrollArea;
    scroll->setObjectName(name + QStringLiteral("Scroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(content);
    d->setWidget(scroll);
    window_->addDockWidget(static_cast<Qt::DockWidgetArea>(area), d);
    if (viewMenu_ != nullptr) {
        viewMenu_->addAction(d->toggleViewAction());
    }
    return d;
}

} // namespace prehensile::widgets
