// The Plan dock: a plan off the GUI thread, the best candidates as thumbnails, a click previews
// one (dashed on the canvas), Apply takes it in one undo step only while the grasp is the one
// planned on.

#include "panels/plan/PlanPanel.h"
#include "WidgetTestSupport.h"
#include "commands/ReplaceGraspCommand.h"
#include "document/GraspDocument.h"

#include <QTest>
#include <QUndoStack>

using namespace prehensile;
using namespace prehensile::widgets;
using prehensile::widgets::test::paperExamplePath;

class PlanPanelTest : public QObject {
    Q_OBJECT
private slots:
    void aPlanShowsTheBestAndApplyIsOneUndoStep();
    void anEditAfterThePlanBlocksApply();
    void aBoxThatCannotBeSearchedIsRefused();
};

namespace {

void load(GraspDocument& doc, const QString& path)
{
    QString error;
    QVERIFY2(doc.load(path, &error), qPrintable(error));
    doc.recomputeNow();
}

bool waitForPlan(PlanPanel& panel)
{
    return QTest::qWaitFor([&] { return !panel.statusText().startsWith(QStringLiteral("Planning")); }, 60000);
}

} // namespace

void PlanPanelTest::aPlanShowsTheBestAndApplyIsOneUndoStep()
{
    GraspDocument doc;
    load(doc, paperExamplePath());
    // The object 0.2 mm low: stable, but the plan finds better (the paper's own pose, 45.7 N/m).
    Grasp low = doc.grasp();
    low.objectPose.y -= 0.0002;
    doc.undoStack()->push(new ReplaceGraspCommand(&doc, QStringLiteral("Move"), doc.grasp(), low));
    const Grasp before = doc.grasp();
    PlanPanel panel(&doc);
    panel.resize(380, 600);
    panel.setCandidates(80);
    std::optional<Grasp> preview;
    int previews = 0;
    connect(&panel, &PlanPanel::previewChanged, &panel, [&](const std::optional<Grasp>& g) {
        preview = g;
        ++previews;
    });
    QVERIFY(panel.plan());
    QVERIFY(waitForPlan(panel));
    QVERIFY2(panel.statusText().contains(QStringLiteral("unit-free lambda_min")), qPrintable(panel.statusText()));
    QVERIFY(panel.thumbnailCount() >= 2);
    QVERIFY(panel.thumbnailCount() <= 10);
    // The best is previewed at once; a click on another previews that one.
    QVERIFY(preview.has_value());
    const Grasp best = *preview;
    QVERIFY(best.objectPose != before.objectPose);
    panel.choose(1);
    QVERIFY(preview.has_value());
    QVERIFY(*preview != best);
    panel.choose(0);
    QVERIFY(*preview == best);
    QCOMPARE(doc.grasp(), before); // nothing changes before Apply
    const int steps = doc.undoStack()->count();
    QVERIFY(panel.apply());
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Apply planned grasp"));
    QVERIFY(doc.grasp() == best);
    QVERIFY(!preview.has_value()); // applied: nothing more to preview
    doc.recomputeNow();
    QCOMPARE(doc.analysis().verdict, Verdict::Stable);
    QVERIFY(!panel.apply()); // applied once
    doc.undoStack()->undo();
    QVERIFY(doc.grasp() == before);
    QVERIFY(previews >= 4);
}

void PlanPanelTest::anEditAfterThePlanBlocksApply()
{
    GraspDocument doc;
    load(doc, paperExamplePath());
    PlanPanel panel(&doc);
    panel.setCandidates(30);
    std::optional<Grasp> preview;
    connect(&panel, &PlanPanel::previewChanged, &panel, [&](const std::optional<Grasp>& g) { preview = g; });
    QVERIFY(panel.plan());
    QVERIFY(waitForPlan(panel));
    QVERIFY(preview.has_value());
    Grasp edited = doc.grasp();
    edited.objectPose.x += 0.001;
    doc.undoStack()->push(new ReplaceGraspCommand(&doc, QStringLiteral("Move"), doc.grasp(), edited));
    QVERIFY(!preview.has_value()); // the candidates are about the grasp as it was
    QVERIFY(!panel.apply());
    QCOMPARE(doc.undoStack()->count(), 1);
}

void PlanPanelTest::aBoxThatCannotBeSearchedIsRefused()
{
    GraspDocument doc;
    load(doc, paperExamplePath());
    Grasp none = doc.grasp();
    none.objectShape = {};
    doc.undoStack()->push(new ReplaceGraspCommand(&doc, QStringLiteral("No outline"), doc.grasp(), none));
    PlanPanel panel(&doc);
    QVERIFY(!panel.plan());
    QVERIFY2(panel.statusText().contains(QStringLiteral("no outline")), qPrintable(panel.statusText()));
    QCOMPARE(panel.thumbnailCount(), 0);
}

QTEST_MAIN(PlanPanelTest)
#include "PlanPanelTest.moc"
