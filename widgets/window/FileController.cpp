#include "window/FileController.h"
#include "window/NewHandDialog.h"

#include "export/SvgExport.h"
#include "geometry/ContactGeometry.h"
#include "geometry/ObjectOutline.h"
#include "import/OutlineImport.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"
#include "model/Validation.h"

#include "commands/ReplaceGraspCommand.h"

#include "document/ExampleGrasps.h"
#include "document/GraspDocument.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QPainterPath>
#include <QSettings>

namespace prehensile::widgets {

namespace {
const QString fileFilter = QObject::tr("Grasp projects (*.grasp.json *.json);;All files (*)");
constexpr int maxRecent = 10;

/// A drawing of `imported`'s outline fitted into a square of `side` px, y up; its message when
/// there is no outline.
QPixmap outlinePreview(const OutlineImport& imported, int side, const QPalette& palette)
{
    QPixmap pixmap(side, side);
    pixmap.fill(palette.color(QPalette::Base));
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    if (!imported.shape) {
        painter.setPen(palette.color(QPalette::Text));
        painter.drawText(pixmap.rect().adjusted(8, 8, -8, -8), Qt::TextWordWrap | Qt::AlignCenter,
                         QString::fromStdString(imported.error));
        return pixmap;
    }
    const std::vector<Eigen::Vector2d> points = ObjectOutline(*imported.shape, Pose2{}).tessellate(1e-5);
    Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300);
    Eigen::Vector2d high = -low;
    for (const Eigen::Vector2d& p : points) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    const double scale = 0.85 * side / std::max((high - low).maxCoeff(), 1e-12);
    const Eigen::Vector2d middle = 0.5 * (low + high);
    QPolygonF polygon;
    for (const Eigen::Vector2d& p : points) {
        polygon << QPointF(0.5 * side + scale * (p.x() - middle.x()), 0.5 * side - scale * (p.y() - middle.y()));
    }
    painter.setPen(QPen(palette.color(QPalette::Highlight), 2.0));
    painter.setBrush(palette.color(QPalette::AlternateBase));
    painter.drawPolygon(polygon);
    return pixmap;
}

/// The list of a drawing's closed shapes with a drawing of the one selected: the index chosen, or
/// -1 when cancelled.
int chooseShape(QWidget* parent, const QString& filePath, const std::vector<std::string>& shapes)
{
    QDialog dialog(parent);
    dialog.setObjectName(QStringLiteral("importOutlineChooser"));
    dialog.setWindowTitle(QObject::tr("Import outline"));
    auto* list = new QListWidget(&dialog);
    for (const std::string& s : shapes) {
        list->addItem(QString::fromStdString(s));
    }
    auto* preview = new QLabel(&dialog);
    preview->setFixedSize(240, 240);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    auto* text = new QLabel(
        QObject::tr("%1 holds %2 closed shapes. Import:").arg(QFileInfo(filePath).fileName()).arg(shapes.size()),
        &dialog);
    auto* row = new QHBoxLayout;
    row->addWidget(list, 1);
    row->addWidget(preview);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addWidget(text);
    layout->addLayout(row);
    layout->addWidget(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    QObject::connect(list, &QListWidget::itemDoubleClicked, &dialog, &QDialog::accept);
    QObject::connect(list, &QListWidget::currentRowChanged, &dialog, [&](int index) {
        OutlineImportOptions options;
        options.element = std::to_string(std::max(index, 0));
        preview->setPixmap(outlinePreview(importOutline(filePath.toStdString(), options), 240, dialog.palette()));
    });
    list->setCurrentRow(0);
    return dialog.exec() == QDialog::Accepted ? list->currentRow() : -1;
}

} // namespace

FileController::FileController(GraspDocument* document, QWidget* window) : document_(document), window_(window) {}

void FileController::fail(const QString& title, const QString& message, const QString& detail)
{
    lastError_ = message;
    emit error(message);
    if (interactive_) {
        QMessageBox box(QMessageBox::Warning, title, message, QMessageBox::Ok, window_);
        box.setInformativeText(detail);
        box.exec();
    }
}

void FileController::opened(const QString& filePath, const QStringList& notes)
{
    const QString where = QDir::toNativeSeparators(filePath);
    if (notes.isEmpty()) {
        emit status(tr("Opened %1").arg(where));
        return;
    }
    const QString message =
        tr("Opened %1: %n value(s) differed from the outline and were taken from it; the document is modified.", "",
           static_cast<int>(notes.size()))
            .arg(where);
    emit status(message);
    if (interactive_) {
        QMessageBox box(QMessageBox::Information, tr("Values taken from the outline"), message, QMessageBox::Ok,
                        window_);
        box.setInformativeText(notes.join(QLatin1Char('\n')));
        box.exec();
    }
}

bool FileController::maybeSave()
{
    if (!document_->isModified() || !interactive_) {
        return true;
    }
    const auto answer =
        QMessageBox::warning(window_, tr("Unsaved changes"),
                             tr("“%1” has unsaved changes. Save them before continuing?").arg(document_->displayName()),
                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) {
        return save();
    }
    return answer == QMessageBox::Discard;
}

bool FileController::newDocument()
{
    if (!maybeSave()) {
        return false;
    }
    document_->reset(ExampleGrasps::newGrasp());
    emit status(tr("New grasp"));
    return true;
}

bool FileController::newDocumentFrom(const Grasp& grasp, const QString& statusText)
{
    if (!maybeSave()) {
        return false;
    }
    document_->reset(grasp);
    emit status(statusText);
    return true;
}

bool FileController::newHand()
{
    NewHandDialog dialog(window_);
    if (dialog.exec() != QDialog::Accepted || !dialog.result().ok()) {
        return false;
    }
    return newDocumentFrom(
        *dialog.result().grasp,
        tr("New hand: %1, stable and layout-valid").arg(QString::fromStdString(dialog.result().grasp->name)));
}

bool FileController::open()
{
    if (!maybeSave()) {
        return false;
    }
    const QString start = document_->filePath().isEmpty() ? ExampleGrasps::projectsDirectory()
                                                          : QFileInfo(document_->filePath()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(window_, tr("Open grasp"), start, fileFilter);
    if (path.isEmpty()) {
        return false;
    }
    QString error;
    QStringList notes;
    if (!document_->load(path, &error, &notes)) {
        fail(tr("Cannot open"), error);
        return false;
    }
    addRecent(path);
    opened(path, notes);
    return true;
}

bool FileController::openFile(const QString& filePath)
{
    if (!maybeSave()) {
        return false;
    }
    QString error;
    QStringList notes;
    if (!document_->load(filePath, &error, &notes)) {
        // The loader names the field; the message names the file too (file-level errors already do).
        fail(tr("Cannot open"), error.isEmpty()            ? tr("%1: cannot be read").arg(filePath)
                                : error.contains(filePath) ? error
                                                           : QStringLiteral("%1: %2").arg(filePath, error));
        return false;
    }
    addRecent(filePath);
    opened(filePath, notes);
    return true;
}

bool FileController::openExample(const QString& filePath)
{
    if (!maybeSave()) {
        return false;
    }
    const LoadResult r = loadProjectFile(filePath.toStdString());
    if (!r.ok()) {
        fail(tr("Cannot open"), QString::fromStdString(r.error.message));
        return false;
    }
    document_->reset(*r.grasp);
    emit status(tr("Opened the example %1 as an untitled copy: Save asks where to keep it")
                    .arg(QFileInfo(filePath).fileName()));
    return true;
}

bool FileController::save()
{
    if (document_->filePath().isEmpty()) {
        return saveAs();
    }
    return saveTo(document_->filePath());
}

bool FileController::saveAs()
{
    QString start = document_->filePath();
    if (start.isEmpty()) {
        start = QDir::homePath() + QLatin1Char('/') + document_->displayName() + QStringLiteral(".grasp.json");
    }
    if (!interactive_) {
        // No one to ask where (scripts, screenshots, tests): nothing is written.
        lastError_ = tr("Save As needs a file name, and there is no one to ask");
        return false;
    }
    QString path = QFileDialog::getSaveFileName(window_, tr("Save grasp as"), start, fileFilter);
    if (path.isEmpty()) {
        return false;
    }
    if (!path.endsWith(QStringLiteral(".json"))) {
        path += QStringLiteral(".grasp.json");
    }
    return saveTo(path);
}

bool FileController::exportDrawing()
{
    QString start = document_->filePath();
    start = start.isEmpty() ? QDir::homePath() + QLatin1Char('/') + document_->displayName() + QStringLiteral(".svg")
                            : QFileInfo(start).path() + QLatin1Char('/') + QFileInfo(start).completeBaseName() +
                                  QStringLiteral(".svg");
    start.replace(QStringLiteral(".grasp.svg"), QStringLiteral(".svg"));
    if (!interactive_) {
        lastError_ = tr("Export Drawing needs a file name, and there is no one to ask");
        return false;
    }
    QString path =
        QFileDialog::getSaveFileName(window_, tr("Export drawing"), start, tr("SVG drawings (*.svg);;All files (*)"));
    if (path.isEmpty()) {
        return false;
    }
    if (!path.endsWith(QStringLiteral(".svg"))) {
        path += QStringLiteral(".svg");
    }
    return exportDrawingTo(path);
}

bool FileController::exportDrawingTo(const QString& filePath)
{
    const std::string svg = exportSvg(document_->grasp(), document_->analysis());
    const SafeWriteResult written = writeFileSafely(filePath.toStdString(), svg);
    if (!written.ok()) {
        const QString error = QString::fromStdString(written.error);
        fail(tr("Cannot export the drawing"), error);
        emit status(tr("Drawing not exported: %1").arg(error));
        return false;
    }
    emit status(tr("Exported the drawing to %1").arg(QDir::toNativeSeparators(filePath)));
    return true;
}

bool FileController::importOutline()
{
    if (!interactive_) {
        lastError_ = tr("Import Outline needs a file name, and there is no one to ask");
        return false;
    }
    const QString start = document_->filePath().isEmpty() ? QDir::homePath() : QFileInfo(document_->filePath()).path();
    const QString path = QFileDialog::getOpenFileName(
        window_, tr("Import outline"), start,
        tr("Drawings (*.svg *.dxf);;SVG drawings (*.svg);;DXF drawings (*.dxf);;All files (*)"));
    return !path.isEmpty() && importOutlineFrom(path);
}

bool FileController::importOutlineFrom(const QString& filePath, const QString& element)
{
    OutlineImportOptions options;
    options.element = element.toStdString();
    OutlineImport imported = prehensile::importOutline(filePath.toStdString(), options);
    if (!imported.shape && element.isEmpty() && imported.elements.size() > 1 && interactive_) {
        const int chosen = chooseShape(window_, filePath, imported.elements);
        if (chosen < 0) {
            return false;
        }
        options.element = std::to_string(chosen);
        imported = prehensile::importOutline(filePath.toStdString(), options);
    }
    const Grasp& before = document_->grasp();
    Grasp after = before;
    QString error = QString::fromStdString(imported.error);
    if (imported.shape) {
        after.objectShape = *imported.shape;
        deriveContactGeometry(after); // the one derivation of kappa_o, for the contacts that follow it
        if (const std::vector<GraspProblem> problems = validateGrasp(after); !problems.empty()) {
            error = tr("with this outline, %1").arg(QString::fromStdString(problems.front().message));
        }
    }
    if (!error.isEmpty()) {
        const QString message = QStringLiteral("%1: %2").arg(QFileInfo(filePath).fileName(), error);
        fail(tr("Cannot import the outline"), message, tr("Nothing was changed."));
        emit status(tr("Outline not imported: %1").arg(message));
        return false;
    }
    document_->undoStack()->push(new ReplaceGraspCommand(document_, tr("Import outline"), before, after));
    emit status(tr("Imported the outline from %1").arg(QDir::toNativeSeparators(filePath)));
    return true;
}

bool FileController::saveTo(const QString& filePath)
{
    QString error;
    if (!document_->save(filePath, &error)) {
        fail(tr("Cannot save"), error,
             tr("Nothing was lost: the file on disk is as it was, and your changes are still here, unsaved. "
                "Free some space or choose another folder with File > Save As."));
        emit status(tr("Not saved: %1").arg(error));
        return false;
    }
    addRecent(filePath);
    emit status(tr("Saved %1").arg(QDir::toNativeSeparators(filePath)));
    return true;
}

bool FileController::revert()
{
    if (document_->filePath().isEmpty() || !document_->isModified()) {
        return false;
    }
    if (interactive_ && QMessageBox::question(
                            window_, tr("Revert"),
                            tr("Discard all changes to “%1” and reload it from disk?").arg(document_->displayName()),
                            QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Discard) {
        return false;
    }
    QString error;
    if (!document_->revert(&error)) {
        fail(tr("Cannot revert"), error);
        return false;
    }
    emit status(tr("Reverted to the saved file"));
    return true;
}

QStringList FileController::recentFiles() const
{
    return QSettings().value(QStringLiteral("recentFiles")).toStringList();
}

QStringList FileController::exampleFiles() const
{
    const QDir dir(ExampleGrasps::projectsDirectory());
    QStringList files;
    for (const QFileInfo& info : dir.entryInfoList({QStringLiteral("*.grasp.json")}, QDir::Files, QDir::Name)) {
        files << info.absoluteFilePath();
    }
    return files;
}

void FileController::addRecent(const QString& filePath)
{
    const QString absolute = QFileInfo(filePath).absoluteFilePath();
    QStringList recent = recentFiles();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > maxRecent) {
        recent.removeLast();
    }
    QSettings().setValue(QStringLiteral("recentFiles"), recent);
    emit recentFilesChanged();
}

} // namespace prehensile::widgets
