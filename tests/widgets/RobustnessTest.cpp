// The editor against what the loader accepts and what a disk does: a grasp at every file limit
// opens, analyses, checks and draws, and a drag on it works (how fast is prehensile-gui-bench's
// business, not this test's); every hostile file of tests/data/hostile opens with its pinned
// verdict or is refused naming the file; on a full disk (a file size limit) Save, autosave,
// export and screenshots fail with the file and the reason, the files on disk keep their bytes
// and the unsaved work stays in the editor.
#include "../core/FileSizeLimit.h"
#include "../core/LimitGrasp.h"
#include "WidgetTestSupport.h"

#include "canvas/GraspCanvas.h"
#include "commands/ValueCommands.h"
#include "document/AutosaveController.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "document/RecoveryStore.h"
#include "geometry/Kinematics.h"
#include "io/ProjectFile.h"
#include "panels/EquilibriumPanel.h"
#include "panels/plots/PlotsPanel.h"
#include "window/AnalysisViews.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

class RobustnessTest : public QObject {
    Q_OBJECT
private slots:
    void aGraspAtEveryLimitOpensAnalysesChecksAndDraws();
    void everyHostileFileOpensWithItsOutcomeOrIsRefusedByName();
    void aFullDiskKeepsTheFilesAndTheUnsavedWork();
};

namespace {

void settle()
{
    for (int k = 0; k < 5; ++k) {
        QApplication::processEvents();
    }
}

/// The text of the Equilibrium panel's internal-force line.
QString internalForcesText(MainWindow& window)
{
    // The panel refreshes while shown: look at its tab, as a user would.
    if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("equilibriumDock"))) {
        dock->raise();
        settle();
    }
    const auto* label =
        window.analysisViews()->equilibriumPanel()->findChild<QLabel*>(QStringLiteral("internalForces"));
    return label != nullptr ? label->text() : QString();
}

} // namespace

void RobustnessTest::aGraspAtEveryLimitOpensAnalysesChecksAndDraws()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("limits.grasp.json"));
    const Grasp limits = prehensile::test::limitGrasp();
    QVERIFY(saveProjectFile(path.toStdString(), limits).ok());

    MainWindow window;
    window.files()->setInteractive(false);
    window.resize(1680, 1050);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY2(window.files()->openFile(path), qPrintable(window.files()->lastError()));
    window.canvas()->fitToView();
    window.document()->recomputeNow();
    window.analysisViews()->checker()->checkNow();
    settle();

    GraspDocument& doc = *window.document();
    QCOMPARE(static_cast<int>(doc.grasp().fingers.size()), GraspLimits::maxFingers);
    const Analysis& a = doc.analysis();
    QVERIFY2(a.valid(), a.reason.c_str());
    QVERIFY(a.stiffness.allFinite());
    QCOMPARE(static_cast<int>(a.sensitivities.size()), GraspLimits::maxFingers * (88 * 5 + 10));
    // Every contact of the equilibrium panel's internal forces, computed on the open.
    QVERIFY2(internalForcesText(window).contains(QStringLiteral("1408 contacts")),
             qPrintable(internalForcesText(window)));
    // The layout checks ran over every link and contact (a finding or a clean list, not "skipped").
    const std::vector<LayoutFinding>& findings = window.analysisViews()->checker()->findings();
    for (const LayoutFinding& f : findings) {
        QVERIFY2(f.kind != FindingKind::ChecksSkipped, f.message.c_str());
    }
    const QImage shot = window.grab().toImage();
    QVERIFY(!shot.isNull());

    // A drag on the grasp (on link 3 of the first finger, dense with contacts: whichever part
    // the press picks moves): one undo step, undone exactly.
    GraspCanvas& canvas = *window.canvas();
    const std::optional<QPointF> grab = canvas.grabPoint(GraspRef::jointRef(0, 3), 0.5);
    QVERIFY(grab.has_value());
    const QPoint from = grab->toPoint();
    mouseDrag(&canvas, from, from + QPoint(0, 12), 6);
    settle();
    QCOMPARE(doc.undoStack()->count(), 1);
    QVERIFY(!(doc.grasp() == limits));
    doc.undoStack()->undo();
    QVERIFY(doc.grasp() == limits);
}

void RobustnessTest::everyHostileFileOpensWithItsOutcomeOrIsRefusedByName()
{
    const QString folder = QStringLiteral(PREHENSILE_SOURCE_DIR "/tests/data/hostile");
    const QJsonObject outcomes =
        QJsonDocument::fromJson(readAll(folder + QStringLiteral("/outcomes.json"))).object().value("files").toObject();
    QVERIFY(outcomes.size() >= 10);
    MainWindow window;
    window.files()->setInteractive(false);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    for (auto it = outcomes.begin(); it != outcomes.end(); ++it) {
        const QString path = folder + QLatin1Char('/') + it.key();
        const QJsonObject expected = it.value().toObject();
        const bool opened = window.files()->openFile(path);
        if (expected.contains(QStringLiteral("refused"))) {
            QVERIFY2(!opened, qPrintable(it.key()));
            const QString message = path + QStringLiteral(": ") + expected.value("refused").toString();
            QVERIFY2(window.files()->lastError().startsWith(message), qPrintable(window.files()->lastError()));
            continue;
        }
        QVERIFY2(opened, qPrintable(window.files()->lastError()));
        window.canvas()->fitToView();
        window.document()->recomputeNow();
        settle();
        const Analysis& a = window.document()->analysis();
        QCOMPARE(QString::fromUtf8(verdictName(a.verdict)), expected.value("verdict").toString());
        // Drawn at the fitted view and zoomed far in and out: no crash, an image.
        QVERIFY(!window.grab().toImage().isNull());
        for (int k = 0; k < 60; ++k) {
            window.canvas()->zoomIn();
        }
        QVERIFY(!window.grab().toImage().isNull());
        for (int k = 0; k < 120; ++k) {
            window.canvas()->zoomOut();
        }
        QVERIFY(!window.grab().toImage().isNull());
    }
}

void RobustnessTest::aFullDiskKeepsTheFilesAndTheUnsavedWork()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("paper.grasp.json"));
    QVERIFY(QFile::copy(paperExamplePath(), path));
    const QByteArray original = readAll(path);

    MainWindow window;
    window.setRecoveryFolder(dir.filePath(QStringLiteral("recovery")));
    window.files()->setInteractive(false);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.files()->openFile(path));
    GraspDocument& doc = *window.document();
    window.startRecovery(false);
    AutosaveController& autosave = *window.autosave();

    // An edit, autosaved while the disk has room: the recovery file holds it.
    Grasp edited = doc.grasp();
    edited.fingers[0].joints[0].initialValue += 0.05;
    doc.undoStack()->push(moveJointCommand(&doc, 0, 0, doc.grasp().fingers[0].joints[0].initialValue,
                                           edited.fingers[0].joints[0].initialValue)
                              .release());
    QVERIFY(autosave.autosaveNow());
    const QString recovery = autosave.store().recoveryPath();
    const QByteArray firstRecovery = readAll(recovery);
    QVERIFY(!firstRecovery.isEmpty());
    // A second edit, then the disk is full.
    doc.undoStack()->push(moveJointCommand(&doc, 1, 0, doc.grasp().fingers[1].joints[0].initialValue,
                                           doc.grasp().fingers[1].joints[0].initialValue - 0.05)
                              .release());
    const Grasp unsaved = doc.grasp();
    const QString plot = dir.filePath(QStringLiteral("eigenvalues.png"));
    const QString shot = dir.filePath(QStringLiteral("window.png"));
    QVERIFY(window.analysisViews()->plotsPanel()->exportCurrent(plot));
    QVERIFY(window.saveScreenshot(shot));
    const QByteArray plotBytes = readAll(plot);
    const QByteArray shotBytes = readAll(shot);
    {
        const prehensile::test::FileSizeLimit full(0);
        QVERIFY(full.ok());
        QVERIFY(!window.files()->saveTo(path));
        const QString saveError = window.files()->lastError();
        QVERIFY2(saveError.startsWith(QStringLiteral("cannot write %1: File too large").arg(path)),
                 qPrintable(saveError));
        QVERIFY(!autosave.autosaveNow());
        QString why;
        QVERIFY(!window.analysisViews()->plotsPanel()->exportCurrent(plot, &why));
        QVERIFY2(why.startsWith(QStringLiteral("cannot write %1: File too large").arg(plot)), qPrintable(why));
        QVERIFY(!window.saveScreenshot(shot, &why));
        QVERIFY2(why.startsWith(QStringLiteral("cannot write %1: File too large").arg(shot)), qPrintable(why));
    }
    QCOMPARE(readAll(path), original);
    QCOMPARE(readAll(recovery), firstRecovery);
    QCOMPARE(readAll(plot), plotBytes);
    QCOMPARE(readAll(shot), shotBytes);
    QVERIFY(doc.isModified());
    QVERIFY(doc.grasp() == unsaved);
    QVERIFY2(window.statusBar()->currentMessage().startsWith(QStringLiteral("Autosave failed: cannot write ")),
             qPrintable(window.statusBar()->currentMessage()));
    // With room again the same Save writes the unsaved work.
    QVERIFY(window.files()->saveTo(path));
    QVERIFY(!doc.isModified());
    const LoadResult back = loadProjectFile(path.toStdString());
    QVERIFY(back.ok());
    QVERIFY(*back.grasp == unsaved);
}

QTEST_MAIN(RobustnessTest)
#include "RobustnessTest.moc"
