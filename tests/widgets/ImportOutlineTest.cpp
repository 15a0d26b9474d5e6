// File > Import Outline (widgets/window/FileController.h): a drawing's closed shape as the
// object's outline in one undo step, the contacts that follow the outline re-derived, a list when
// the drawing has several shapes, and every hostile drawing refused with nothing changed.
#include "WidgetTestSupport.h"

#include "document/ExampleGrasps.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QLabel>
#include <QListWidget>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

using namespace prehensile;
using namespace prehensile::widgets;

namespace {

QString dataFile(const QString& name)
{
    return QStringLiteral(PREHENSILE_SOURCE_DIR "/tests/data/import/") + name;
}

/// The paper example with every contact following the outline.
Grasp followingPaperExample()
{
    Grasp g = ExampleGrasps::paperExample();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.kappaObjectFromOutline = true;
            }
        }
    }
    return g;
}

} // namespace

class ImportOutlineTest : public QObject {
    Q_OBJECT
private slots:
    void theMenuHasTheAction();
    void anImportIsOneUndoStepAndReappliesKappa();
    void severalShapesOfferAList();
    void hostileDrawingsChangeNothing();
};

void ImportOutlineTest::theMenuHasTheAction()
{
    MainWindow window;
    const auto* action = window.findChild<QAction*>(QStringLiteral("importOutlineAction"));
    QVERIFY(action != nullptr);
    QCOMPARE(action->text(), QStringLiteral("&Import Outline…"));
}

// The circle of 20 mm (an SVG <circle> picked by its id): every contact that follows the outline
// takes kappa_o = 1/r = 50 1/m (the circle's curvature is exact: to rounding, 1e-12); one undo
// step, whose undo gives back the grasp exactly and whose redo the imported one. A DXF drawing
// imports the same way.
void ImportOutlineTest::anImportIsOneUndoStepAndReappliesKappa()
{
    GraspDocument doc;
    doc.reset(followingPaperExample());
    const Grasp before = doc.grasp();
    FileController files(&doc, nullptr);
    files.setInteractive(false);
    QVERIFY2(files.importOutlineFrom(dataFile(QStringLiteral("ellipse-and-circle.svg")), QStringLiteral("disc")),
             qPrintable(files.lastError()));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Import outline"));
    QCOMPARE(doc.grasp().objectShape.kind, OutlineKind::Circle);
    int contacts = 0;
    for (const Finger& f : doc.grasp().fingers) {
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                QVERIFY(std::abs(c.kappaObject - 50.0) <= 50.0 * 1e-12);
                ++contacts;
            }
        }
    }
    QVERIFY(contacts > 0);
    const Grasp imported = doc.grasp();
    doc.undoStack()->undo();
    QVERIFY(doc.grasp() == before);
    doc.undoStack()->redo();
    QVERIFY(doc.grasp() == imported);

    QVERIFY2(files.importOutlineFrom(dataFile(QStringLiteral("rounded-rectangle.dxf"))), qPrintable(files.lastError()));
    QCOMPARE(doc.undoStack()->count(), 2);
    QCOMPARE(doc.grasp().objectShape.kind, OutlineKind::Path);
    QCOMPARE(doc.grasp().objectShape.path.size(), std::size_t{8});
}

// Several closed shapes: without anyone to ask, refused with the list and nothing changed; with
// the list shown (and the selected shape drawn beside it), the shape chosen in it is imported.
void ImportOutlineTest::severalShapesOfferAList()
{
    GraspDocument doc;
    doc.reset(followingPaperExample());
    const Grasp before = doc.grasp();
    FileController files(&doc, nullptr);
    files.setInteractive(false);
    QVERIFY(!files.importOutlineFrom(dataFile(QStringLiteral("ellipse-and-circle.svg"))));
    QVERIFY2(files.lastError().contains(QStringLiteral("0: ellipse \"oval\"")), qPrintable(files.lastError()));
    QVERIFY(doc.grasp() == before);
    QCOMPARE(doc.undoStack()->count(), 0);

    files.setInteractive(true);
    QStringList offered;
    bool previewed = false;
    QTimer::singleShot(0, this, [&offered, &previewed] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        QVERIFY(dialog != nullptr);
        QCOMPARE(dialog->objectName(), QStringLiteral("importOutlineChooser"));
        auto* list = dialog->findChild<QListWidget*>();
        QVERIFY(list != nullptr);
        for (int i = 0; i < list->count(); ++i) {
            offered << list->item(i)->text();
        }
        list->setCurrentRow(1);
        for (const QLabel* label : dialog->findChildren<QLabel*>()) {
            previewed = previewed || !label->pixmap().isNull();
        }
        dialog->accept();
    });
    QVERIFY2(files.importOutlineFrom(dataFile(QStringLiteral("ellipse-and-circle.svg"))),
             qPrintable(files.lastError()));
    QCOMPARE(offered, QStringList({QStringLiteral("0: ellipse \"oval\""), QStringLiteral("1: circle \"disc\"")}));
    QVERIFY(previewed); // the selected shape is drawn beside the list
    QCOMPARE(doc.grasp().objectShape.kind, OutlineKind::Circle);
    QCOMPARE(doc.undoStack()->count(), 1);
}

// Every hostile SVG: refused with a message naming the file (and within it the element, the
// attribute or the line), the grasp and the undo stack as they were.
void ImportOutlineTest::hostileDrawingsChangeNothing()
{
    GraspDocument doc;
    doc.reset(followingPaperExample());
    const Grasp before = doc.grasp();
    FileController files(&doc, nullptr);
    files.setInteractive(false);
    QStringList errors;
    connect(&files, &FileController::error, this, [&errors](const QString& m) { errors << m; });
    const QDir hostile(dataFile(QStringLiteral("svg-hostile")));
    const QStringList names = hostile.entryList({QStringLiteral("*.svg")}, QDir::Files);
    QVERIFY(names.size() >= 25);
    for (const QString& name : names) {
        QVERIFY2(!files.importOutlineFrom(hostile.filePath(name)), qPrintable(name));
        QVERIFY2(files.lastError().startsWith(name + QStringLiteral(": ")), qPrintable(files.lastError()));
        QVERIFY(doc.grasp() == before);
        QCOMPARE(doc.undoStack()->count(), 0);
    }
    QCOMPARE(errors.size(), names.size());
}

QTEST_MAIN(ImportOutlineTest)
#include "ImportOutlineTest.moc"
