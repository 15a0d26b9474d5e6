#include "window/MainWindow.h"

#include "canvas/GraspCanvas.h"
#include "commands/ActuateCommand.h"
#include "commands/CloseHandCommand.h"
#include "document/ExampleGrasps.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "document/SafeSave.h"
#include "io/ProjectFile.h"
#include "panels/AnalysisPanel.h"
#include "panels/EquilibriumPanel.h"
#include "panels/PropertiesPanel.h"
#include "presentation/AnalysisFormat.h"
#include "presentation/VerdictModel.h"
#include "window/AnalysisViews.h"
#include "window/AppTheme.h"
#include "window/DialogFocus.h"
#include "window/EditController.h"
#include "window/FileController.h"
#include "window/ScreenFit.h"
#include "window/StatusBar.h"
#include "window/UndoToolActions.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QLayout>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <algorithm>

namespace prehensile::widgets {

namespace {

/// Gives a status bar label a fixed size that fits its text, grown when a longer text needs it.
/// The status bar is part of the window's layout: a label that asks for a new size re-lays out the
/// whole window, and the cursor position and lambda_min change on every drag move. Of fixed size,
/// the label is only repainted.
void growToFit(QLabel* label)
{
    const QSize fits = label->sizeHint().expandedTo(label->minimumSize());
    if (label->minimumSize() != fits || label->maximumSize() != fits) {
        label->setFixedSize(fits);
    }
}

} // namespace

MainWindow::MainWindow()
    : document_(std::make_unique<GraspDocument>()), files_(std::make_unique<FileController>(document_.get(), this)),
      edits_(std::make_unique<EditController>(document_.get()))
{
    setObjectName(QStringLiteral("MainWindow"));
    setStatusBar(new StatusBar(this));
    canvas_ = new GraspCanvas(document_.get(), this);
    setCentralWidget(canvas_);
    new DialogFocus(this, canvas_); // owned by the window
    createActions();
    createMenus();
    createDocks();
    views_ = std::make_unique<AnalysisViews>(this, document_.get(), canvas_,
                                             menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu")));
    connect(views_.get(), &AnalysisViews::status, this,
            [this](const QString& m) { statusBar()->showMessage(m, 8000); });

    cursorLabel_ = new QLabel;
    zoomLabel_ = new QLabel;
    verdictLabel_ = new QLabel;
    verdictLabel_->setObjectName(QStringLiteral("statusVerdict"));
    verdictLabel_->setAlignment(Qt::AlignCenter);
    cursorLabel_->setMinimumWidth(170);
    statusBar()->addPermanentWidget(cursorLabel_);
    statusBar()->addPermanentWidget(zoomLabel_);
    statusBar()->addPermanentWidget(verdictLabel_);
    connect(canvas_, &GraspCanvas::cursorMoved, this, [this](double x, double y) {
        cursorLabel_->setText(tr("x %1 mm   y %2 mm").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2));
        growToFit(cursorLabel_);
    });
    connect(canvas_, &GraspCanvas::zoomChanged, this,
            [this](double pxPerMm) { zoomLabel_->setText(tr("%1 px/mm").arg(pxPerMm, 0, 'g', 3)); });
    connect(canvas_, &GraspCanvas::contextMenuRequested, this, [this](const QPoint& at) {
        QMenu menu(this);
        menu.addAction(addJointAction_);
        menu.addAction(addContactAction_);
        menu.addAction(addFingerAction_);
        menu.addSeparator();
        menu.addAction(removeAction_);
        menu.addSeparator();
        menu.addAction(fitAction_);
        menu.exec(at);
    });
    connect(files_.get(), &FileController::status, this,
            [this](const QString& m) { statusBar()->showMessage(m, 5000); });
    connect(files_.get(), &FileController::recentFilesChanged, this, &MainWindow::rebuildRecentMenu);
    connect(properties_, &PropertiesPanel::rejected, this,
            [this](const QString& m) { statusBar()->showMessage(m.section(QLatin1Char('\n'), 0, 0), 8000); });

    connect(document_.get(), &GraspDocument::fileChanged, this, &MainWindow::updateTitle);
    connect(document_.get(), &GraspDocument::modifiedChanged, this, &MainWindow::updateTitle);
    // One verdict model for the status bar, the banner and the badge: computed once per change.
    connect(views_->verdict(), &VerdictModel::changed, this, &MainWindow::updateVerdict);
    analysis_->setVerdictModel(views_->verdict());
    canvas_->setVerdictModel(views_->verdict());
    connect(document_.get(), &GraspDocument::selectionChanged, this, &MainWindow::updateActions);
    connect(document_.get(), &GraspDocument::structureChanged, this, &MainWindow::updateActions);
    connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateActions);

    fitToScreen();
    arrangeDocks();
    readSettings();
    rebuildRecentMenu();
    rebuildExampleMenu();
    updateTitle();
    updateActions();
}

MainWindow::~MainWindow()
{
    autosave_.reset(); // a normal close: the recovery file goes
    // The document goes last, and clearing its undo stack signals a change of the modified state:
    // that must not reach this half-destroyed window (its controllers are gone by then).
    disconnect(document_.get(), nullptr, this, nullptr);
    disconnect(document_->undoStack(), nullptr, this, nullptr);
    // The widgets refer to the document: delete them first.
    delete takeCentralWidget();
    delete propertiesDock_;
    delete analysisDock_;
    delete historyDock_;
    views_->deleteDocks();
}

void MainWindow::createActions()
{
    QStyle* s = style();
    auto make = [this](const QString& text, const QKeySequence& key, const QIcon& icon = {}) {
        auto* a = new QAction(icon, text, this);
        if (!key.isEmpty()) {
            a->setShortcut(key);
        }
        return a;
    };
    newAction_ = make(tr("&New"), QKeySequence::New, s->standardIcon(QStyle::SP_FileIcon));
    newHandAction_ = make(tr("New &Hand…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    newHandAction_->setObjectName(QStringLiteral("newHandAction"));
    newHandAction_->setToolTip(tr("A hand from a template round an object, closed and balanced: a stable, "
                                  "layout-valid grasp in one step, with a preview"));
    openAction_ = make(tr("&Open…"), QKeySequence::Open, s->standardIcon(QStyle::SP_DialogOpenButton));
    saveAction_ = make(tr("&Save"), QKeySequence::Save, s->standardIcon(QStyle::SP_DialogSaveButton));
    // Spelled out: QKeySequence::SaveAs is empty on some platforms (no shortcut at all on X11 here).
    saveAsAction_ = make(tr("Save &As…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    saveAsAction_->setObjectName(QStringLiteral("saveAsAction"));
    exportDrawingAction_ = make(tr("&Export Drawing…"), {});
    exportDrawingAction_->setObjectName(QStringLiteral("exportDrawingAction"));
    exportDrawingAction_->setToolTip(tr("The grasp as the canvas draws it, as an SVG drawing to scale in mm, with "
                                        "the verdict and eigenvalues"));
    importOutlineAction_ = make(tr("&Import Outline…"), {});
    importOutlineAction_->setObjectName(QStringLiteral("importOutlineAction"));
    importOutlineAction_->setToolTip(tr("A closed shape of an SVG or DXF drawing as the object's outline, in one "
                                        "undo step"));
    revertAction_ = make(tr("&Revert"), {});
    recoverAction_ = make(tr("Recover Unsaved &Work…"), {});
    recoverAction_->setEnabled(false); // until startRecovery()
    quitAction_ = make(tr("&Quit"), QKeySequence::Quit);
    undoAction_ = document_->undoStack()->createUndoAction(this, tr("&Undo"));
    undoAction_->setShortcut(QKeySequence::Undo);
    undoAction_->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
    redoAction_ = document_->undoStack()->createRedoAction(this, tr("&Redo"));
    redoAction_->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redoAction_->setIcon(s->standardIcon(QStyle::SP_ArrowForward));
    undoTools_ = new UndoToolActions(undoAction_, redoAction_, this);
    addFingerAction_ = make(tr("Add &Finger"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F));
    addJointAction_ = make(tr("Add &Joint"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_J));
    addContactAction_ = make(tr("Add &Contact"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    removeAction_ = make(tr("&Delete"), QKeySequence::Delete, s->standardIcon(QStyle::SP_TrashIcon));
    closeHandAction_ = make(tr("&Close Hand"), QKeySequence(Qt::CTRL | Qt::Key_K));
    closeHandAction_->setObjectName(QStringLiteral("closeHandAction"));
    actuateAction_ = make(tr("&Actuate"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_K));
    actuateAction_->setObjectName(QStringLiteral("actuateAction"));
    actuateAction_->setToolTip(tr("Close the tendon-driven fingers as their tendons pull against the return springs, "
                                  "as one undo step (docs/analysis.md, \"Actuation\")"));
    // What the verdict points to when the grasp is not in equilibrium (docs/gui.md).
    balanceAction_ = make(tr("&Balance Forces"), QKeySequence(Qt::CTRL | Qt::Key_B));
    balanceAction_->setObjectName(QStringLiteral("balanceForcesAction"));
    balanceAction_->setToolTip(tr("Find contact forces that balance the load, with the Equilibrium dock's minimum "
                                  "force, as one undo step (Ctrl+B)"));
    keepClosedAction_ = make(tr("&Keep Fingers on the Object"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K));
    keepClosedAction_->setObjectName(QStringLiteral("keepClosedAction"));
    keepClosedAction_->setCheckable(true);
    keepClosedAction_->setToolTip(tr("Moving the object, a finger base, a link length or the outline re-places the "
                                     "fingers on the object and re-balances the forces, in the same undo step"));
    closeHandAction_->setToolTip(tr("Close every finger onto the object outline, base to tip, place the contacts "
                                    "where the pads touch and balance the forces (Ctrl+K)"));
    fitAction_ = make(tr("&Fit to View"), QKeySequence(Qt::Key_F));
    zoomInAction_ = make(tr("Zoom &In"), QKeySequence::ZoomIn);
    zoomOutAction_ = make(tr("Zoom &Out"), QKeySequence::ZoomOut);
    darkAction_ = make(tr("&Dark Theme"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D));
    darkAction_->setCheckable(true);
    resetLayoutAction_ = make(tr("&Reset Layout"), {});
    resetLayoutAction_->setObjectName(QStringLiteral("resetLayoutAction"));
    connect(resetLayoutAction_, &QAction::triggered, this, [this] {
        fitToScreen();
        arrangeDocks();
    });
    aboutAction_ = make(tr("&About Prehensile"), {});
    for (QAction* a : {addFingerAction_, addJointAction_, addContactAction_, removeAction_, fitAction_, zoomInAction_,
                       zoomOutAction_}) {
        a->setShortcutContext(Qt::WindowShortcut);
    }
    removeAction_->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});

    connect(newAction_, &QAction::triggered, files_.get(), &FileController::newDocument);
    connect(newHandAction_, &QAction::triggered, files_.get(), &FileController::newHand);
    connect(openAction_, &QAction::triggered, files_.get(), &FileController::open);
    connect(saveAction_, &QAction::triggered, files_.get(), &FileController::save);
    connect(saveAsAction_, &QAction::triggered, files_.get(), &FileController::saveAs);
    connect(exportDrawingAction_, &QAction::triggered, files_.get(), &FileController::exportDrawing);
    connect(importOutlineAction_, &QAction::triggered, files_.get(), &FileController::importOutline);
    connect(revertAction_, &QAction::triggered, files_.get(), &FileController::revert);
    connect(recoverAction_, &QAction::triggered, this, [this] { offerRecovery(true); });
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);
    connect(addFingerAction_, &QAction::triggered, edits_.get(), &EditController::addFinger);
    connect(addJointAction_, &QAction::triggered, edits_.get(), &EditController::addJoint);
    connect(addContactAction_, &QAction::triggered, edits_.get(), &EditController::addContact);
    connect(removeAction_, &QAction::triggered, edits_.get(), &EditController::removeSelected);
    connect(closeHandAction_, &QAction::triggered, this, [this] { closeHand(); });
    connect(actuateAction_, &QAction::triggered, this, [this] {
        QString why;
        QString summary;
        if (auto command = ActuateCommand::create(document_.get(), &why, &summary)) {
            document_->undoStack()->push(command.release());
            statusBar()->showMessage(tr("Actuated: %1").arg(summary), 15000);
        } else {
            statusBar()->showMessage(why.replace(QLatin1Char('\n'), QLatin1Char(' ')), 15000);
        }
    });
    connect(balanceAction_, &QAction::triggered, this, [this] {
        if (views_ && views_->equilibriumPanel() != nullptr) {
            views_->equilibriumPanel()->balance(); // its message goes to the status bar
        }
    });
    connect(keepClosedAction_, &QAction::toggled, document_.get(), &GraspDocument::setKeepFingersClosed);
    connect(document_.get(), &GraspDocument::keepFingersClosedChanged, keepClosedAction_, &QAction::setChecked);
    connect(document_.get(), &GraspDocument::keepClosedProblem, this, [this](const QString& problem) {
        statusBar()->showMessage(tr("Fingers not kept on the object: %1").arg(problem), 8000);
    });
    connect(document_.get(), &GraspDocument::keepClosedChanges, this, [this](const QString& changes) {
        statusBar()->showMessage(tr("Fingers kept on the object: %1").arg(changes), 8000);
    });
    connect(fitAction_, &QAction::triggered, canvas_, &GraspCanvas::fitToView);
    connect(zoomInAction_, &QAction::triggered, canvas_, &GraspCanvas::zoomIn);
    connect(zoomOutAction_, &QAction::triggered, canvas_, &GraspCanvas::zoomOut);
    connect(darkAction_, &QAction::toggled, this, &MainWindow::setDarkTheme);
    connect(aboutAction_, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About Prehensile"),
                           tr("<h3>Prehensile %1</h3><p>Quasi-static stability of frictionless planar enveloping "
                              "grasps: drag the fingers, links and contacts and watch the grasp stiffness "
                              "H<sup>fs</sup> and its eigenvalues change.</p>")
                               .arg(QCoreApplication::applicationVersion()));
    });
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(newAction_);
    file->addAction(newHandAction_);
    file->addAction(openAction_);
    exampleMenu_ = file->addMenu(tr("Open &Example"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addAction(saveAction_);
    file->addAction(saveAsAction_);
    file->addAction(importOutlineAction_);
    file->addAction(exportDrawingAction_);
    file->addAction(revertAction_);
    file->addAction(recoverAction_);
    file->addSeparator();
    file->addAction(quitAction_);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(undoAction_);
    edit->addAction(redoAction_);
    edit->addSeparator();
    edit->addAction(addFingerAction_);
    edit->addAction(addJointAction_);
    edit->addAction(addContactAction_);
    edit->addAction(removeAction_);
    edit->addSeparator();
    edit->addAction(closeHandAction_);
    edit->addAction(actuateAction_);
    edit->addAction(balanceAction_);
    edit->addAction(keepClosedAction_);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("viewMenu"));
    view->addAction(fitAction_);
    view->addAction(zoomInAction_);
    view->addAction(zoomOutAction_);
    view->addSeparator();
    view->addAction(darkAction_);
    view->addAction(resetLayoutAction_);
    view->addSeparator();

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(aboutAction_);

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->setMovable(false);
    bar->addAction(openAction_);
    bar->addAction(saveAction_);
    bar->addSeparator();
    bar->addAction(undoTools_->undo());
    bar->addAction(undoTools_->redo());
    bar->addSeparator();
    bar->addAction(addFingerAction_);
    bar->addAction(addJointAction_);
    bar->addAction(closeHandAction_);
    bar->addAction(addContactAction_);
    bar->addAction(removeAction_);
    bar->addSeparator();
    bar->addAction(fitAction_);
}

void MainWindow::createDocks()
{
    properties_ = new PropertiesPanel(document_.get());
    analysis_ = new AnalysisPanel(document_.get());
    auto* history = new QUndoView(document_->undoStack());
    history->setEmptyLabel(tr("<opened file>"));
    history->setObjectName(QStringLiteral("history"));
    // Every entry is one line: without this the list measures each of them again on every edit,
    // which grows with the history (seconds per edit after a long session).
    history->setUniformItemSizes(true);

    auto dock = [this](QWidget* w, const QString& title, const QString& name, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"))->addAction(d->toggleViewAction());
        return d;
    };
    propertiesDock_ = dock(properties_, tr("Properties"), QStringLiteral("propertiesDock"), Qt::LeftDockWidgetArea);
    historyDock_ = dock(history, tr("History"), QStringLiteral("historyDock"), Qt::LeftDockWidgetArea);
    analysisDock_ = dock(analysis_, tr("Analysis"), QStringLiteral("analysisDock"), Qt::RightDockWidgetArea);
}

void MainWindow::arrangeDocks()
{
    // Two columns round the canvas, which keeps the largest area: the selection's properties over
    // History | Mode Animation on the left; the verdict and eigenvalues over Checks | Equilibrium |
    // Sensitivities | Plots | Optimise | Plan on the right. Column widths follow the window (1280 to 1680 px wide).
    auto named = [this](const char* name) { return findChild<QDockWidget*>(QString::fromLatin1(name)); };
    QDockWidget* mode = named("modeDock");
    QDockWidget* checks = named("checksDock");
    QDockWidget* equilibrium = named("equilibriumDock");
    QDockWidget* sensitivity = named("sensitivityDock");
    QDockWidget* plots = named("plotsDock");
    QDockWidget* optimise = named("optimiseDock");
    QDockWidget* plan = named("planDock");
    for (QDockWidget* d : {propertiesDock_, historyDock_, mode, analysisDock_, checks, equilibrium, sensitivity, plots,
                           optimise, plan}) {
        if (d == nullptr) {
            return; // the analysis views are not built yet
        }
        d->setFloating(false);
        d->show();
    }
    addDockWidget(Qt::LeftDockWidgetArea, propertiesDock_);
    splitDockWidget(propertiesDock_, historyDock_, Qt::Vertical);
    tabifyDockWidget(historyDock_, mode);
    addDockWidget(Qt::RightDockWidgetArea, analysisDock_);
    splitDockWidget(analysisDock_, checks, Qt::Vertical);
    tabifyDockWidget(checks, equilibrium);
    tabifyDockWidget(equilibrium, sensitivity);
    tabifyDockWidget(sensitivity, plots);
    tabifyDockWidget(plots, optimise);
    tabifyDockWidget(optimise, plan);
    historyDock_->raise();
    checks->raise();
    const QSize before = size();
    if (layout() != nullptr) {
        layout()->activate();
    }
    const int w = width();
    const int h = std::max(canvas_->height(), 300); // the height of the dock columns
    const int left = std::clamp(static_cast<int>(0.25 * w), 340, 380);
    const int right = std::clamp(static_cast<int>(0.29 * w), 426, 500);
    resizeDocks({propertiesDock_, analysisDock_}, {left, right}, Qt::Horizontal);
    resizeDocks({propertiesDock_, historyDock_}, {h * 3 / 5, h * 2 / 5}, Qt::Vertical);
    // The Analysis dock as high as its verdict, eigenvalues and H^fs need (they are in view
    // without scrolling), the tabs beneath at least a third of the column; the rest to the tabs.
    const int title = analysisDock_->height() - analysisDock_->widget()->height();
    const int analysis = std::min(analysis_->heightThroughStiffness(right) + std::max(title, 0) + 4, h * 2 / 3);
    resizeDocks({analysisDock_, checks}, {std::max(analysis, h / 2), h - std::max(analysis, h / 2)}, Qt::Vertical);
    if (size() != before && isVisible()) {
        resize(before); // arranging the docks never grows the window past its screen
    }
}

void MainWindow::fitToScreen(const QRect& available)
{
    QRect area = available;
    if (area.isEmpty()) {
        const QScreen* on = screen() != nullptr ? screen() : QGuiApplication::primaryScreen();
        if (on == nullptr) {
            return;
        }
        area = on->availableGeometry();
    }
    // The frame is the window manager's; known once the window is shown (none offscreen).
    const QRect frame = frameGeometry();
    const QRect inside = geometry();
    const QMargins margins = isVisible() ? QMargins(inside.left() - frame.left(), inside.top() - frame.top(),
                                                    frame.right() - inside.right(), frame.bottom() - inside.bottom())
                                         : QMargins();
    if (layout() != nullptr) {
        layout()->activate();
    }
    setGeometry(fitWindowToScreen(preferredSize, minimumSizeHint(), area, margins));
    fittedSize_ = size();
}

void MainWindow::showEvent(QShowEvent* event)
{
    QMainWindow::showEvent(event);
    if (!docksPlaced_) {
        docksPlaced_ = true;
        arrangeDocks(); // for the size the window is shown at
    }
    if (!geometryPlaced_) {
        geometryPlaced_ = true;
        // The first start: with the window manager's frame known, the window fits the screen
        // (the size set before showing it had no frame to count), unless it was sized since.
        QTimer::singleShot(0, this, [this] {
            const QScreen* on = screen();
            if (on != nullptr && size() == fittedSize_ && !on->availableGeometry().contains(frameGeometry())) {
                fitToScreen();
                arrangeDocks();
            }
        });
    }
}

void MainWindow::openPaperExample()
{
    // An untitled copy, as Open Example gives: Save never overwrites the shipped file.
    const QString path = ExampleGrasps::projectsDirectory() + QStringLiteral("/paper-example.grasp.json");
    const LoadResult r = QFileInfo::exists(path) ? loadProjectFile(path.toStdString()) : LoadResult{};
    document_->reset(r.ok() ? *r.grasp : ExampleGrasps::paperExample());
    if (QFileInfo::exists(path) && !r.ok()) {
        statusBar()->showMessage(
            tr("%1 (showing the built-in paper example)").arg(QString::fromStdString(r.error.message)), 8000);
    }
}

void MainWindow::updateTitle()
{
    setWindowTitle(QStringLiteral("%1[*] — Prehensile").arg(document_->displayName()));
    setWindowModified(document_->isModified());
    revertAction_->setEnabled(document_->isModified() && !document_->filePath().isEmpty());
}

void MainWindow::updateVerdict()
{
    const Analysis& a = document_->analysis();
    const AnalysisFormat::ShownVerdict& shown = views_->verdict()->shown();
    QString text = shown.title;
    if (shown.layoutInvalid) {
        text += tr("   (%1)").arg(AnalysisFormat::verdictTitle(a.verdict).toLower());
    } else if (a.valid()) {
        text += tr("   λ_min %1 %2")
                    .arg(AnalysisFormat::number(a.eigenvalues(0), a.stiffness.cwiseAbs().maxCoeff()),
                         AnalysisFormat::eigenvalueUnit(a.eigenvectors.col(0)));
    }
    // The way out in a few words; the hints in full in the tooltip.
    const QString brief = AnalysisFormat::hintBrief(a, document_->grasp());
    if (!brief.isEmpty() && !shown.layoutInvalid) {
        text += tr("   · %1").arg(brief);
    }
    verdictLabel_->setText(text);
    verdictLabel_->setToolTip(AnalysisFormat::hints(a, document_->grasp()));
    const int key = views_->verdict()->key();
    if (verdictLabel_->property("verdict").toInt() != key) {
        verdictLabel_->setProperty("verdict", key);
        verdictLabel_->setStyleSheet(QStringLiteral("QLabel { color: white; background: %1; padding: 2px 10px; "
                                                    "border-radius: 3px; font-weight: bold; }")
                                         .arg(shown.colour.name()));
    }
    growToFit(verdictLabel_);
}

bool MainWindow::closeHand()
{
    QString why;
    QString explanation;
    auto command = CloseHandCommand::create(document_.get(), 0.0, &why, &explanation);
    if (!command) {
        statusBar()->showMessage(why.section(QLatin1Char('\n'), 0, 1).replace(QLatin1Char('\n'), QLatin1Char(' ')),
                                 15000);
        if (isVisible() && why.contains(QLatin1Char('\n'))) {
            QMessageBox box(QMessageBox::Warning, tr("Close Hand"), why.section(QLatin1Char('\n'), 0, 0),
                            QMessageBox::Ok, this);
            box.setInformativeText(why.section(QLatin1Char('\n'), 1));
            box.exec();
        }
        return false;
    }
    document_->undoStack()->push(command.release());
    statusBar()->showMessage(tr("Hand closed onto the object: %1").arg(explanation), 15000);
    return true;
}

void MainWindow::updateActions()
{
    addJointAction_->setEnabled(edits_->canAddJoint());
    addContactAction_->setEnabled(edits_->canAddContact());
    removeAction_->setEnabled(edits_->canRemove());
    updateTitle();
}

void MainWindow::rebuildRecentMenu()
{
    recentMenu_->clear();
    const QStringList recent = files_->recentFiles();
    for (const QString& path : recent) {
        QAction* a = recentMenu_->addAction(QDir::toNativeSeparators(path));
        connect(a, &QAction::triggered, this, [this, path] { files_->openFile(path); });
    }
    recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::rebuildExampleMenu()
{
    exampleMenu_->clear();
    for (const QString& path : files_->exampleFiles()) {
        QString name = QFileInfo(path).fileName();
        name.chop(QStringLiteral(".grasp.json").size());
        QAction* a = exampleMenu_->addAction(name);
        connect(a, &QAction::triggered, this, [this, path] { files_->openExample(path); });
    }
    if (exampleMenu_->isEmpty()) {
        QAction* a = exampleMenu_->addAction(tr("paper-example (built in)"));
        connect(a, &QAction::triggered, this, [this] {
            if (files_->maybeSave()) {
                document_->reset(ExampleGrasps::paperExample());
            }
        });
    }
}

void MainWindow::setDarkTheme(bool dark)
{
    AppTheme::apply(dark);
    canvas_->setDark(dark);
    if (darkAction_->isChecked() != dark) {
        darkAction_->setChecked(dark);
    }
}

void MainWindow::readSettings()
{
    QSettings settings;
    // A remembered geometry (Qt moves it onto a screen that has room); else the first start's.
    geometryPlaced_ = restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    // A saved arrangement of this layout's version; else the default, placed at the first show.
    docksPlaced_ = restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), dockStateVersion);
    setDarkTheme(settings.value(QStringLiteral("window/dark"), false).toBool());
    document_->setKeepFingersClosed(settings.value(QStringLiteral("edit/keepFingersClosed"), false).toBool());
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState(dockStateVersion));
    settings.setValue(QStringLiteral("window/dark"), darkAction_->isChecked());
    settings.setValue(QStringLiteral("edit/keepFingersClosed"), document_->keepsFingersClosed());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!files_->maybeSave()) {
        event->ignore();
        return;
    }
    writeSettings();
    if (autosave_) {
        autosave_->shutdown();
    }
    event->accept();
}

bool MainWindow::saveScreenshot(const QString& filePath, QString* error)
{
    document_->recomputeNow();
    QApplication::processEvents();
    return saveImageSafely(grab().toImage(), filePath, error);
}

// ---- autosave and recovery ---------------------------------------------------------------

void MainWindow::startRecovery(bool offerRestore)
{
    if (!autosave_) {
        autosave_ = std::make_unique<AutosaveController>(document_.get(), recoveryFolder_);
        connect(autosave_.get(), &AutosaveController::failed, this,
                [this](const QString& m) { statusBar()->showMessage(m, 15000); });
    }
    autosave_->start();
    recoverAction_->setEnabled(true);
    if (offerRestore) {
        offerRecovery(false);
    }
}

int MainWindow::recoverUnsavedWork()
{
    return offerRecovery(true);
}

int MainWindow::offerRecovery(bool sayWhenNone)
{
    if (!autosave_) {
        return 0;
    }
    const AutosaveController::Outcome outcome = autosave_->recover(
        [this](const RecoveryStore::Entry& e) { return recoveryChooser_ ? recoveryChooser_(e) : askAboutRecovery(e); },
        [this] { return files_->maybeSave(); });
    if (!outcome.errors.isEmpty()) {
        statusBar()->showMessage(outcome.errors.first(), 15000);
    } else if (outcome.restored > 0) {
        statusBar()->showMessage(tr("Restored the unsaved changes to %1").arg(outcome.restoredNames.join(tr(", "))),
                                 8000);
    } else if (sayWhenNone && outcome.discarded + outcome.kept == 0) {
        statusBar()->showMessage(tr("No unsaved work to recover"), 5000);
    }
    return outcome.restored;
}

AutosaveController::Choice MainWindow::askAboutRecovery(const RecoveryStore::Entry& entry)
{
    const QString time = QLocale().toString(entry.savedAt.toLocalTime(), QLocale::ShortFormat);
    QMessageBox box(this);
    box.setWindowTitle(tr("Recover Unsaved Work"));
    QPushButton* restore = nullptr;
    if (entry.ok()) {
        box.setIcon(QMessageBox::Question);
        box.setText(tr("Prehensile did not close normally. Restore the unsaved changes to “%1”, autosaved at %2?")
                        .arg(entry.displayName, time));
        if (!entry.originalPath.isEmpty()) {
            box.setInformativeText(
                tr("They open as unsaved changes to %1.").arg(QDir::toNativeSeparators(entry.originalPath)));
        }
        restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
    } else {
        box.setIcon(QMessageBox::Warning);
        box.setText(tr("Prehensile did not close normally, but the changes to “%1” autosaved at %2 cannot be "
                       "restored.")
                        .arg(entry.displayName, time));
        box.setInformativeText(entry.error);
    }
    QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    QPushButton* keep = box.addButton(tr("Keep for Later"), QMessageBox::RejectRole);
    box.setDefaultButton(restore != nullptr ? restore : keep);
    box.setEscapeButton(keep);
    box.exec();
    if (box.clickedButton() == restore && restore != nullptr) {
        return AutosaveController::Choice::Restore;
    }
    return box.clickedButton() == discard ? AutosaveController::Choice::Discard
                                          : AutosaveController::Choice::KeepForLater;
}

} // namespace prehensile::widgets
