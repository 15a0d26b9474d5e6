// Open, edit, save, reopen gives the same grasp; a bad file shows its error and keeps the
// current document; saving goes through QSaveFile and reports failures.
#include "WidgetTestSupport.h"

#include "commands/ValueCommands.h"
#include "document/ExampleGrasps.h"
#include "io/ProjectFile.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

class FileRoundTripTest : public QObject {
    Q_OBJECT
private slots:
    void openEditSaveReopenGivesEqualGrasps();
    void badFileShowsItsErrorAndKeepsTheDocument();
    void saveToAnUnwritablePlaceFailsAndKeepsTheModifiedMark();
    void aProjectThatWouldNotLoadBackIsNotWritten();
    void exampleProjectsOpen();
    void windowRendersToAPng();
    void examplesOpenAsUntitledCopies();
    void saveAsHasItsShortcut();
    void aStoredKappaThatDiffersFromTheOutlineIsTakenFromItAtOpen();
    void theExamplesAreFoundBesideTheExecutable();
    void exportDrawingWritesAnSvgQtRendersToScale();
};

void FileRoundTripTest::openEditSaveReopenGivesEqualGrasps()
{
    QTemporaryDir dir;
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    QString error;
    const QString path = dir.filePath(QStringLiteral("a.grasp.json"));
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    GraspDocument reopened;
    QVERIFY2(reopened.load(path, &error), qPrintable(error));
    QVERIFY(reopened.grasp() == doc.grasp());

    reopened.setSelection(GraspRef::contactRef(0, 0, 0));
    Contact c = reopened.contact(GraspRef::contactRef(0, 0, 0));
    c.kappaObject = 87.5;
    c.surfaceStiffness(0, 1) = c.surfaceStiffness(1, 0) = 12.0;
    reopened.setContact(GraspRef::contactRef(0, 0, 0), c);
    reopened.setJointValue(1, 1, -1.2345678901234567);
    reopened.setFingerBase(0, {0.0123, -0.0011, 0.1});
    QVERIFY2(reopened.save(path, &error), qPrintable(error));
    QCOMPARE(reopened.filePath(), QFileInfo(path).absoluteFilePath());

    GraspDocument third;
    QVERIFY2(third.load(path, &error), qPrintable(error));
    QVERIFY(third.grasp() == reopened.grasp());
    QVERIFY(!third.isModified());
}

void FileRoundTripTest::badFileShowsItsErrorAndKeepsTheDocument()
{
    QTemporaryDir dir;
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    doc.setJointValue(0, 0, 0.5); // an unsaved edit too
    const Grasp before = doc.grasp();
    FileController files(&doc, nullptr);
    files.setInteractive(false);
    QStringList errors;
    connect(&files, &FileController::error, this, [&errors](const QString& m) { errors << m; });

    const QString bad = dir.filePath(QStringLiteral("bad.grasp.json"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"format_version\": 1, \"fingers\": [ { \"joints\": [ { \"stiffness\": -3 } ] } ] ");
    f.close();
    QVERIFY(!files.openFile(bad));
    QCOMPARE(errors.size(), 1);
    QVERIFY(!errors[0].isEmpty());
    QVERIFY(doc.grasp() == before);
    QVERIFY(doc.filePath().isEmpty());

    QVERIFY(!files.openFile(dir.filePath(QStringLiteral("missing.grasp.json"))));
    QCOMPARE(errors.size(), 2);
    QVERIFY(errors[1].contains(QStringLiteral("missing.grasp.json")));
    QVERIFY(doc.grasp() == before);

    // Every bad file of the core's test set is refused with a message.
    const QDir badDir(QStringLiteral(PREHENSILE_SOURCE_DIR "/tests/data/bad"));
    for (const QFileInfo& info : badDir.entryInfoList({QStringLiteral("*.json")}, QDir::Files)) {
        QVERIFY2(!files.openFile(info.absoluteFilePath()), qPrintable(info.fileName()));
        QVERIFY(!files.lastError().isEmpty());
        QVERIFY(doc.grasp() == before);
    }
}

void FileRoundTripTest::aProjectThatWouldNotLoadBackIsNotWritten()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("kept.grasp.json"));
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    QString error;
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    const QByteArray saved = readAll(path);
    // A name longer than the loader accepts (no editor field lets one through; a replace can).
    Grasp g = doc.grasp();
    g.fingers[0].name = std::string(300, 'x');
    doc.replaceGrasp(g);
    QVERIFY(!doc.save(path, &error));
    QVERIFY2(error == QStringLiteral("cannot write %1: the project would not load back: fingers[0].name: expected a "
                                     "string of at most 256 bytes, got one of 300 bytes")
                          .arg(path),
             qPrintable(error));
    QCOMPARE(readAll(path), saved); // the file on disk is untouched
}

void FileRoundTripTest::saveToAnUnwritablePlaceFailsAndKeepsTheModifiedMark()
{
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    doc.undoStack()->push(new QUndoCommand); // any entry: the document is modified
    QVERIFY(doc.isModified());
    QString error;
    QVERIFY(!doc.save(QStringLiteral("/proc/no-such-dir/x.grasp.json"), &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(doc.isModified());
}

void FileRoundTripTest::exampleProjectsOpen()
{
    const QDir dir(QStringLiteral(PREHENSILE_SOURCE_DIR "/projects"));
    const auto files = dir.entryInfoList({QStringLiteral("*.grasp.json")}, QDir::Files);
    QVERIFY(files.size() >= 8); // the shipped examples: none missing, none skipped
    for (const QFileInfo& info : files) {
        GraspDocument doc;
        QString error;
        QVERIFY2(doc.load(info.absoluteFilePath(), &error), qPrintable(info.fileName() + ": " + error));
        QVERIFY(!doc.grasp().fingers.empty());
    }
}

void FileRoundTripTest::windowRendersToAPng()
{
    QTemporaryDir dir;
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString png = dir.filePath(QStringLiteral("w.png"));
    QVERIFY(window.saveScreenshot(png));
    const QImage image(png);
    QCOMPARE(image.width(), window.width() * static_cast<int>(window.devicePixelRatio()));
    QVERIFY(window.windowTitle().contains(QStringLiteral("Prehensile")));
}

void FileRoundTripTest::examplesOpenAsUntitledCopies()
{
    // File > Open Example and the paper example shown at start are untitled copies: Save asks
    // where (here, without a dialog, it saves nothing) and the shipped file keeps its bytes.
    MainWindow window;
    window.files()->setInteractive(false);
    const QString shipped = QStringLiteral(PREHENSILE_SOURCE_DIR "/projects/paper-example.grasp.json");
    QFile in(shipped);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray bytes = in.readAll();
    in.close();
    QVERIFY(window.files()->openExample(shipped));
    QVERIFY(window.document()->filePath().isEmpty());
    QCOMPARE(window.document()->grasp().name, std::string("Paper example (Section 6)"));
    window.openPaperExample();
    QVERIFY(window.document()->filePath().isEmpty());
    QVERIFY(!window.files()->save()); // no file to save to without asking
    QVERIFY(in.open(QIODevice::ReadOnly));
    QCOMPARE(in.readAll(), bytes);
}

void FileRoundTripTest::exportDrawingWritesAnSvgQtRendersToScale()
{
    MainWindow window;
    QVERIFY(window.findChild<QAction*>(QStringLiteral("exportDrawingAction")) != nullptr);
    QTemporaryDir dir;
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    FileController files(&doc, nullptr);
    files.setInteractive(false); // a failure is reported, not shown in a box
    const QString path = dir.filePath(QStringLiteral("paper.svg"));
    QVERIFY(files.exportDrawingTo(path));
    QSvgRenderer svg(path);
    QVERIFY(svg.isValid());
    // One user unit is one mm: the right finger's first joint (0.01, 0) m is at (10, -0) mm, in the view box.
    QVERIFY(svg.elementExists(QStringLiteral("fingers[0].joints[0].joint")));
    const QRectF joint = svg.boundsOnElement(QStringLiteral("fingers[0].joints[0].joint"));
    QVERIFY2(std::abs(joint.center().x() - 10.0) < 1e-3 && std::abs(joint.center().y()) < 1e-3,
             qPrintable(QStringLiteral("%1, %2").arg(joint.center().x()).arg(joint.center().y())));
    QVERIFY(svg.viewBoxF().contains(joint));
    // An unwritable place: refused, nothing written.
    QVERIFY(!files.exportDrawingTo(dir.filePath(QStringLiteral("no/such/folder/paper.svg"))));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("no/such/folder/paper.svg"))));
}

void FileRoundTripTest::saveAsHasItsShortcut()
{
    MainWindow window;
    const auto* saveAs = window.findChild<QAction*>(QStringLiteral("saveAsAction"));
    QVERIFY(saveAs != nullptr);
    QCOMPARE(saveAs->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
}

void FileRoundTripTest::aStoredKappaThatDiffersFromTheOutlineIsTakenFromItAtOpen()
{
    // A file whose contact follows the outline (a stadium end, 100 1/m) but stores 90: the editor
    // opens it with 100, says so and marks the document modified; a move and its undo keep 100
    // and the mark; what is saved is what the CLI analyses, and the editor analysed the same.
    QTemporaryDir dir;
    GraspDocument source;
    source.reset(ExampleGrasps::paperExample());
    Grasp g = source.grasp();
    QVERIFY(g.objectShape.kind != OutlineKind::None);
    Contact& c = g.fingers[0].joints[0].link.contacts[0];
    c.kappaObjectFromOutline = true;
    c.kappaObject = 90.0;
    const QString path = dir.filePath(QStringLiteral("stale.grasp.json"));
    QFile out(path);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QByteArray::fromStdString(serializeProject(g)));
    out.close();

    GraspDocument doc;
    FileController files(&doc, nullptr);
    files.setInteractive(false);
    QStringList statuses;
    connect(&files, &FileController::status, this, [&statuses](const QString& m) { statuses << m; });
    QVERIFY(files.openFile(path));
    const GraspRef ref = GraspRef::contactRef(0, 0, 0);
    QCOMPARE(doc.contact(ref).kappaObject, 100.0);
    QVERIFY(doc.isModified());
    QVERIFY(!statuses.isEmpty() && statuses.last().contains(QStringLiteral("taken from it")));

    Pose2 moved = doc.grasp().objectPose;
    moved.x += 0.001;
    doc.undoStack()->push(moveObjectCommand(&doc, doc.grasp().objectPose, moved).release());
    doc.undoStack()->undo();
    QCOMPARE(doc.contact(ref).kappaObject, 100.0);
    QVERIFY(doc.isModified());

    doc.recomputeNow();
    const LoadResult cli = loadProjectFile(path.toStdString()); // what prehensile-cli analyses
    QVERIFY(cli.ok());
    QCOMPARE(cli.notes.size(), std::size_t(1));
    QVERIFY(analyze(*cli.grasp).eigenvalues == doc.analysis().eigenvalues);
    QString error;
    QVERIFY2(doc.save(path, &error), qPrintable(error));
    const LoadResult saved = loadProjectFile(path.toStdString());
    QVERIFY(saved.ok() && saved.notes.empty());
    QVERIFY(*saved.grasp == doc.grasp());
}

void FileRoundTripTest::theExamplesAreFoundBesideTheExecutable()
{
    // No path of the source tree is built in: the build tree has share/prehensile/projects (a
    // link to projects/), found from the executable as an installed editor finds its own.
    const QString found = ExampleGrasps::projectsDirectory();
    QCOMPARE(found, QDir(QStringLiteral(PREHENSILE_SOURCE_DIR "/projects")).canonicalPath());
    QVERIFY(QFileInfo::exists(found + QStringLiteral("/paper-example.grasp.json")));
    QTemporaryDir elsewhere;
    QFile copy(elsewhere.filePath(QStringLiteral("paper-example.grasp.json")));
    QVERIFY(copy.open(QIODevice::WriteOnly));
    copy.close();
    qputenv("PREHENSILE_PROJECTS", elsewhere.path().toUtf8());
    QCOMPARE(ExampleGrasps::projectsDirectory(), QDir(elsewhere.path()).canonicalPath());
    qunsetenv("PREHENSILE_PROJECTS");
}

QTEST_MAIN(FileRoundTripTest)
#include "FileRoundTripTest.moc"
