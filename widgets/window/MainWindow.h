#pragma once

#include "document/AutosaveController.h"

#include <QMainWindow>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;

namespace prehensile::widgets {

class AnalysisPanel;
class AnalysisViews;
class EditController;
class FileController;
class GraspCanvas;
class GraspDocument;
class PropertiesPanel;
class UndoToolActions;

/// The editor window: the canvas in the middle; docks for Properties, Analysis and the undo
/// History (their layout remembered with QSettings); menus File, Edit, View, Help; a toolbar; a
/// status bar with the cursor position in mm, the zoom and the verdict.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow();
    ~MainWindow() override;

    GraspDocument* document() const { return document_.get(); }
    GraspCanvas* canvas() const { return canvas_; }
    PropertiesPanel* propertiesPanel() const { return properties_; }
    AnalysisPanel* analysisPanel() const { return analysis_; }
    /// Edit > Close Hand (Ctrl+K): closes every finger onto the outline as one undo step; the
    /// problems, when it cannot, go to the status bar and a message box. Returns whether it closed.
    bool closeHand();
    FileController* files() const { return files_.get(); }
    EditController* edits() const { return edits_.get(); }
    AnalysisViews* analysisViews() const { return views_.get(); }

    /// Opens the paper example from projects/, or builds it when the file is not there.
    void openPaperExample();
    void setDarkTheme(bool dark);
    /// Renders the window to a PNG (works with the offscreen platform), written safely; false
    /// with `error` naming the file and the reason when it cannot be written.
    bool saveScreenshot(const QString& filePath, QString* error = nullptr);

    /// Starts autosaving the document (docs/gui.md, "Autosave and recovery"); with offerRestore,
    /// first offers the work of every session that did not close normally, one question each.
    void startRecovery(bool offerRestore);
    /// Offers the orphaned recovery entries (File > Recover Unsaved Work); returns how many were
    /// restored. Does nothing before startRecovery().
    int recoverUnsavedWork();
    /// Where the recovery files live (default RecoveryStore::defaultFolder()); set it before
    /// startRecovery().
    void setRecoveryFolder(const QString& folder) { recoveryFolder_ = folder; }
    /// Answers the question about each orphan instead of a message box (tests).
    void setRecoveryChooser(AutosaveController::Chooser chooser) { recoveryChooser_ = std::move(chooser); }
    /// Null before startRecovery().
    AutosaveController* autosave() const { return autosave_.get(); }

    /// The default arrangement of the docks for the window's size (View > Reset Layout); it
    /// never changes the window's size.
    void arrangeDocks();
    /// Sizes and places the window for the first start and View > Reset Layout: the preferred
    /// size where the screen has room, else the area `available` (default: the window's screen's
    /// availableGeometry), frame included (fitWindowToScreen).
    void fitToScreen(const QRect& available = {});
    /// The window's size where the screen has room for it.
    static constexpr QSize preferredSize{1680, 1050};

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void updateTitle();
    void updateVerdict();
    void updateActions();
    void rebuildRecentMenu();
    void rebuildExampleMenu();
    void readSettings();
    void writeSettings();
    int offerRecovery(bool sayWhenNone);
    AutosaveController::Choice askAboutRecovery(const RecoveryStore::Entry& entry);

    std::unique_ptr<GraspDocument> document_;
    std::unique_ptr<FileController> files_;
    std::unique_ptr<EditController> edits_;
    std::unique_ptr<AnalysisViews> views_;
    std::unique_ptr<AutosaveController> autosave_;
    QString recoveryFolder_;
    AutosaveController::Chooser recoveryChooser_;
    GraspCanvas* canvas_ = nullptr;
    PropertiesPanel* properties_ = nullptr;
    AnalysisPanel* analysis_ = nullptr;
    QDockWidget* propertiesDock_ = nullptr;
    QDockWidget* analysisDock_ = nullptr;
    QDockWidget* historyDock_ = nullptr;
    /// Version of the saved dock arrangement: a state saved by an older layout is not restored.
    static constexpr int dockStateVersion = 4;
    bool docksPlaced_ = false;    ///< restored from the settings, or arranged at the first show
    bool geometryPlaced_ = false; ///< restored from the settings, or fitted at the first show
    QSize fittedSize_;            ///< the size fitToScreen() gave
    QMenu* recentMenu_ = nullptr;
    QMenu* exampleMenu_ = nullptr;
    QLabel* cursorLabel_ = nullptr;
    QLabel* zoomLabel_ = nullptr;
    QLabel* verdictLabel_ = nullptr;

    QAction* newAction_ = nullptr;
    QAction* newHandAction_ = nullptr;
    QAction* resetLayoutAction_ = nullptr;
    QAction* openAction_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* saveAsAction_ = nullptr;
    QAction* exportDrawingAction_ = nullptr;
    QAction* importOutlineAction_ = nullptr;
    QAction* revertAction_ = nullptr;
    QAction* recoverAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    UndoToolActions* undoTools_ = nullptr;
    QAction* addFingerAction_ = nullptr;
    QAction* addJointAction_ = nullptr;
    QAction* addContactAction_ = nullptr;
    QAction* removeAction_ = nullptr;
    QAction* closeHandAction_ = nullptr;
    QAction* actuateAction_ = nullptr;
    QAction* balanceAction_ = nullptr;
    QAction* keepClosedAction_ = nullptr;
    QAction* fitAction_ = nullptr;
    QAction* zoomInAction_ = nullptr;
    QAction* zoomOutAction_ = nullptr;
    QAction* darkAction_ = nullptr;
    QAction* aboutAction_ = nullptr;
};

} // namespace prehensile::widgets
