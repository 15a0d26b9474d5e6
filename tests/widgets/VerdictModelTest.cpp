// The verdict as the editor shows it comes from one VerdictModel (widgets/presentation): it says
// what the banner, the canvas badge and the status bar show, and it signals once per new analysis
// and not for new findings that leave the error count as it was.
#include "WidgetTestSupport.h"

#include "canvas/GraspCanvas.h"
#include "commands/ReplaceGraspCommand.h"
#include "document/ExampleGrasps.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "panels/AnalysisPanel.h"
#include "presentation/VerdictModel.h"
#include "window/AnalysisViews.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace prehensile;
using namespace prehensile::widgets;

class VerdictModelTest : public QObject {
    Q_OBJECT
private slots:
    void signalsOncePerAnalysisAndNotForTheSameErrorCount();
    void theWindowsViewsShowTheOneModel();
};

void VerdictModelTest::signalsOncePerAnalysisAndNotForTheSameErrorCount()
{
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    LayoutChecker checker(&doc);
    checker.checkNow();
    VerdictModel model(&doc);
    model.setLayoutChecker(&checker);
    QCOMPARE(model.verdict(), doc.analysis().verdict);
    QCOMPARE(model.layout().errors, checker.errorCount());
    QSignalSpy changed(&model, &VerdictModel::changed);

    Pose2 pose = doc.grasp().objectPose;
    pose.x += 1e-4; // 0.1 mm: the verdict and the layout stay as they are
    QVERIFY(doc.setObjectPose(pose));
    doc.recomputeNow();
    QCOMPARE(changed.count(), 1);
    const int errors = checker.errorCount();
    checker.checkNow(); // new findings, the same error count: nothing shown changes
    QCOMPARE(checker.errorCount(), errors);
    QCOMPARE(changed.count(), 1);
    // The quality is the grasp's, computed with the analysis.
    QCOMPARE(model.quality().forceClosure, graspQuality(doc.grasp()).forceClosure);
    QCOMPARE(model.quality().epsilonL1, graspQuality(doc.grasp()).epsilonL1);
}

void VerdictModelTest::theWindowsViewsShowTheOneModel()
{
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    GraspDocument* doc = window.document();
    const VerdictModel* model = window.analysisViews()->verdict();
    Grasp bare = doc->grasp();
    for (Finger& f : bare.fingers) {
        f.baseContacts.clear();
        for (Joint& j : f.joints) {
            j.link.contacts.clear();
        }
    }
    for (const Grasp& g : {doc->grasp(), bare}) {
        doc->undoStack()->push(new ReplaceGraspCommand(doc, QStringLiteral("Replace"), doc->grasp(), g));
        doc->recomputeNow();
        QTest::qWait(20);
        const QString title = model->shown().title;
        QCOMPARE(model->verdict(), doc->analysis().verdict);
        QCOMPARE(window.analysisPanel()->bannerText(), title.toUpper());
        QCOMPARE(window.canvas()->badgeText(), title.toUpper());
        const auto* status = window.findChild<QLabel*>(QStringLiteral("statusVerdict"));
        QVERIFY(status != nullptr);
        QVERIFY2(status->text().startsWith(title), qPrintable(status->text()));
        QCOMPARE(window.analysisPanel()->qualityText().startsWith(QStringLiteral("Force closure: yes")),
                 model->quality().forceClosure);
    }
    QCOMPARE(model->shown().title.toUpper(), QStringLiteral("NO ANALYSIS"));
}

QTEST_MAIN(VerdictModelTest)
#include "VerdictModelTest.moc"
