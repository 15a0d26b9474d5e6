#pragma once

#include <QObject>
#include <QStringList>

class QWidget;

namespace prehensile {
struct Grasp;
}

namespace prehensile::widgets {

class GraspDocument;

/// File commands of the main window: New, Open, Open Example, Open Recent, Save, Save As and
/// Revert, asking before unsaved changes are lost. Errors are shown in a message box (or only
/// reported through error() when not interactive, as in tests and headless rendering).
class FileController : public QObject {
    Q_OBJECT
public:
    FileController(GraspDocument* document, QWidget* window);

    void setInteractive(bool interactive) { interactive_ = interactive; }

    bool newDocument();
    /// Opens `grasp` as a new untitled document (as New does, asking to save changes first).
    bool newDocumentFrom(const Grasp& grasp, const QString& statusText);
    /// File > New Hand...: the template dialog; OK opens its stable, valid grasp as newDocumentFrom does.
    bool newHand();
    bool open();
    bool openFile(const QString& filePath);
    /// Opens a shipped example as an untitled copy: Save asks where to keep it, so the example
    /// in projects/ is never overwritten.
    bool openExample(const QString& filePath);
    bool save();
    bool saveAs();
    bool saveTo(const QString& filePath);
    bool revert();
    /// File > Export Drawing...: the grasp as an SVG drawing (core/export/SvgExport.h), with its
    /// legend, where the user says; exportDrawingTo writes it to a given file.
    bool exportDrawing();
    bool exportDrawingTo(const QString& filePath);
    /// File > Import Outline...: a drawing's closed shape (SVG or DXF, core/import/OutlineImport.h)
    /// becomes the object's outline in one undo step, the contacts that follow the outline taking
    /// its curvature; when the drawing has several, a list to choose from. importOutlineFrom
    /// imports a given file, `element` picking a shape as import-outline's --element does. A
    /// drawing that cannot be read is shown in a message box naming the element or line, and
    /// nothing changes.
    bool importOutline();
    bool importOutlineFrom(const QString& filePath, const QString& element = {});
    /// Asks whether to save unsaved changes; false when the user cancels.
    bool maybeSave();

    QStringList recentFiles() const;
    QStringList exampleFiles() const;
    QString lastError() const { return lastError_; }

signals:
    void recentFilesChanged();
    void error(const QString& message);
    void status(const QString& message);

private:
    void addRecent(const QString& filePath);
    void fail(const QString& title, const QString& message, const QString& detail = {});
    /// Says a file was opened; the values the loader changed (notes) in a message too.
    void opened(const QString& filePath, const QStringList& notes);

    GraspDocument* document_;
    QWidget* window_;
    bool interactive_ = true;
    QString lastError_;
};

} // namespace prehensile::widgets
