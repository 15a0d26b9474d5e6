// The Optimise dock: parameters with bounds, a run off the GUI thread with the objective plotted
// per evaluation, Cancel, and Apply as one undo step only for a feasible design that is still
// the one the run started from.

#include "panels/optimise/OptimisePanel.h"
#include "WidgetTestSupport.h"
#include "commands/ReplaceGraspCommand.h"
#include "document/GraspDocument.h"
#include "mechanics/ParameterPath.h"
#include "panels/SensitivityTable.h"
#include "panels/optimise/OptimiseRunner.h"

#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <qcustomplot.h>

using namespace prehensile;
using namespace prehensile::widgets;
using prehensile::widgets::test::paperExamplePath;

class OptimisePanelTest : public QObject {
    Q_OBJECT
private slots:
    void aRunMakesTheSqueezeStableAndApplyIsOneUndoStep();
    void anInfeasibleRunAppliesNothing();
    void anEditDuringTheRunBlocksApply();
    void badBoundsAreRefusedNamingTheParameter();
    void cancelStopsTheRun();
    void partsAreAddedFromTheSelection();
    void applyKeepsARebalancedForceWithinItsBounds();
    void boundsBeyondAnyRangeAreRefusedAsTheCliRefusesThem();
};

namespace {

QString squeezePath()
{
    return QStringLiteral(PREHENSILE_SOURCE_DIR "/projects/unstable-squeeze.grasp.json");
}

void load(GraspDocument& doc, const QString& path)
{
    QString error;
    QVERIFY2(doc.load(path, &error), qPrintable(error));
    doc.recomputeNow();
}

void addForces(OptimisePanel& panel)
{
    for (const char* c :
         {"fingers[0].joints[0]", "fingers[0].joints[1]", "fingers[1].joints[0]", "fingers[1].joints[1]"}) {
        QVERIFY(panel.addParameter(QString::fromLatin1(c) + QStringLiteral(".contacts[0].normal_force"),
                                   std::pair{0.5, 4.0}));
    }
}

bool waitForResult(OptimisePanel& panel)
{
    return QTest::qWaitFor([&] { return !panel.runner()->running() && panel.result().has_value(); }, 20000);
}

} // namespace

void OptimisePanelTest::aRunMakesTheSqueezeStableAndApplyIsOneUndoStep()
{
    GraspDocument doc;
    load(doc, squeezePath());
    QCOMPARE(doc.analysis().verdict, Verdict::Unstable);
    OptimisePanel panel(&doc);
    panel.resize(380, 600);
    addForces(panel);
    QCOMPARE(panel.parameterCount(), 4);
    panel.setRebalance(true);
    std::optional<Grasp> preview;
    connect(&panel, &OptimisePanel::previewChanged, &panel, [&](const std::optional<Grasp>& g) { preview = g; });
    QVERIFY(panel.run());
    QVERIFY(panel.runner()->running());
    QVERIFY(waitForResult(panel));
    const OptimiseResult& r = *panel.result();
    QVERIFY2(r.feasible, r.message.c_str());
    // Every evaluation with a value is a point of the live plot: feasible ones in graph 0.
    int plotted = 0;
    for (int g = 0; g < 2; ++g) {
        plotted += panel.plot()->graph(g)->dataCount();
    }
    int finite = 0;
    for (const OptimiseEvaluation& e : r.evaluations) {
        finite += std::isfinite(e.objective) ? 1 : 0;
    }
    QCOMPARE(plotted, finite);
    // The best values stand beside the current ones.
    QCOMPARE(panel.table()->item(0, 4)->text(), QString::number(r.best.values(0), 'g', 6));
    QCOMPARE(doc.analysis().verdict, Verdict::Unstable); // nothing changes before Apply
    // The best design is drawn beside the current one until it is applied.
    QVERIFY(preview.has_value());
    QVERIFY(*preview == *r.grasp);
    const int steps = doc.undoStack()->count();
    QVERIFY(panel.apply());
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Apply optimised design"));
    doc.recomputeNow();
    QCOMPARE(doc.analysis().verdict, Verdict::Stable);
    QCOMPARE(panel.table()->item(3, 3)->text(), QString::number(r.best.values(3), 'g', 6)); // "Now" follows
    QVERIFY(!panel.apply());                                                                // applied once
    doc.undoStack()->undo();
    doc.recomputeNow();
    QCOMPARE(doc.analysis().verdict, Verdict::Unstable);
    QVERIFY(!doc.isModified());
}

void OptimisePanelTest::anInfeasibleRunAppliesNothing()
{
    GraspDocument doc;
    load(doc, squeezePath());
    OptimisePanel panel(&doc);
    addForces(panel);
    panel.setRebalance(true);
    panel.setMinimumForce(5.0);
    QVERIFY(panel.run());
    QVERIFY(waitForResult(panel));
    QVERIFY(!panel.result()->feasible);
    QVERIFY2(panel.statusText().contains(QStringLiteral("below the minimum 5 N")), qPrintable(panel.statusText()));
    QVERIFY(!panel.apply());
    QCOMPARE(doc.undoStack()->count(), 0);
}

void OptimisePanelTest::anEditDuringTheRunBlocksApply()
{
    GraspDocument doc;
    load(doc, squeezePath());
    OptimisePanel panel(&doc);
    addForces(panel);
    panel.setRebalance(true);
    QVERIFY(panel.run());
    // The user goes on editing while it runs: the result is about the design as it was.
    Grasp edited = doc.grasp();
    edited.objectPose.x += 0.001;
    doc.undoStack()->push(new ReplaceGraspCommand(&doc, QStringLiteral("Move"), doc.grasp(), edited));
    QVERIFY(waitForResult(panel));
    QVERIFY(panel.result()->feasible);
    QVERIFY(!panel.apply());
    QVERIFY2(panel.statusText().contains(QStringLiteral("run again")), qPrintable(panel.statusText()));
    QCOMPARE(doc.undoStack()->count(), 1);
}

void OptimisePanelTest::badBoundsAreRefusedNamingTheParameter()
{
    GraspDocument doc;
    load(doc, paperExamplePath());
    OptimisePanel panel(&doc);
    const QString kf = QStringLiteral("fingers[0].joints[0].contacts[0].kappa_f");
    QVERIFY(panel.addParameter(kf, std::pair{400.0, 50.0}));
    QVERIFY(!panel.run());
    QVERIFY2(panel.statusText().startsWith(kf + QStringLiteral(": expected a lower bound below the upper bound")),
             qPrintable(panel.statusText()));
    QVERIFY(!panel.runner()->running());
    QVERIFY(!panel.addParameter(kf)); // listed already
    QVERIFY(!panel.addParameter(QStringLiteral("fingers[9].base.x")));
    QVERIFY2(panel.statusText().startsWith(QStringLiteral("fingers[9]")), qPrintable(panel.statusText()));
}

void OptimisePanelTest::cancelStopsTheRun()
{
    GraspDocument doc;
    load(doc, paperExamplePath());
    OptimisePanel panel(&doc);
    QVERIFY(panel.addParameter(QStringLiteral("fingers[0].joints[0].contacts[0].position"), std::pair{0.005, 0.035}));
    QVERIFY(panel.addParameter(QStringLiteral("fingers[1].joints[0].contacts[0].position"), std::pair{0.005, 0.035}));
    OptimiseOptions o;
    o.method = OptimiserMethod::Multistart;
    o.starts = 1000;
    o.maxEvaluations = 100000;
    o.steps.rebalance = true;
    o.cleanLayout = true; // a layout check at every evaluation
    panel.setOptions(o);
    QVERIFY(panel.run());
    QVERIFY(panel.runner()->running()); // on its worker thread: run() returned at once
    panel.cancel();
    QVERIFY(!panel.runner()->running());
    // Whatever the worker had done, its result is dropped: nothing arrives, nothing to apply.
    panel.runner()->wait();
    QTest::qWait(50);
    QVERIFY(!panel.result().has_value());
    QVERIFY(panel.statusText().startsWith(QStringLiteral("Cancelled")));
    QVERIFY(!panel.apply());
}

void OptimisePanelTest::partsAreAddedFromTheSelection()
{
    GraspDocument doc;
    load(doc, paperExamplePath());
    OptimisePanel panel(&doc);
    QVERIFY(!panel.addSelection()); // nothing selected
    doc.setSelection(GraspRef::contactRef(1, 1, 0));
    QVERIFY(panel.addSelection());
    QCOMPARE(panel.parameterCount(), 2);
    QCOMPARE(panel.parameterPath(0), QStringLiteral("fingers[1].joints[1].contacts[0].kappa_f"));
    QCOMPARE(panel.parameterPath(1), QStringLiteral("fingers[1].joints[1].contacts[0].normal_force"));
    // A normal force to change turns re-balancing on: alone it would leave the equilibrium.
    QVERIFY2(panel.statusText().contains(QStringLiteral("re-balanced at every step")), qPrintable(panel.statusText()));
    doc.setSelection(GraspRef::jointRef(0, 1));
    QVERIFY(panel.addSelection());
    QCOMPARE(panel.parameterPath(2), QStringLiteral("fingers[0].joints[1].stiffness"));
}

void OptimisePanelTest::applyKeepsARebalancedForceWithinItsBounds()
{
    // As the CLI did, Apply wrote 3.628 N for bounds 3 to 3.5 N: the re-balance moved the force.
    GraspDocument doc;
    load(doc, squeezePath());
    OptimisePanel panel(&doc);
    const QString path = QStringLiteral("fingers[0].joints[0].contacts[0].normal_force");
    QVERIFY(panel.addParameter(path, std::pair{3.0, 3.5})); // turns re-balancing on
    QVERIFY(panel.run());
    QVERIFY(waitForResult(panel));
    QVERIFY2(panel.result()->feasible, panel.result()->message.c_str());
    QVERIFY(panel.apply());
    Grasp applied = doc.grasp();
    const double force = resolveParameter(applied, path.toStdString()).ref.value();
    QVERIFY2(force >= 3.0 && force <= 3.5, qPrintable(QString::number(force, 'g', 17)));
}

void OptimisePanelTest::boundsBeyondAnyRangeAreRefusedAsTheCliRefusesThem()
{
    // +-1.7e308 were narrowed to +-1e9 in silence and the run went ahead; the CLI refuses them.
    // The same rule and the same words here.
    GraspDocument doc;
    load(doc, paperExamplePath());
    OptimisePanel panel(&doc);
    const QString kf = QStringLiteral("fingers[0].joints[0].contacts[0].kappa_f");
    QVERIFY(panel.addParameter(kf, std::pair{-1.7e308, 1.7e308}));
    QVERIFY(!panel.run());
    QVERIFY(!panel.runner()->running());
    std::vector<DesignParameter> parameters{{kf.toStdString(), -1.7e308, 1.7e308}};
    const std::string core = optimiseInputError(doc.grasp(), parameters, OptimiseOptions{});
    QVERIFY(!core.empty());
    QCOMPARE(panel.statusText(), QString::fromStdString(core));
    QVERIFY2(panel.statusText().startsWith(kf + QStringLiteral(": expected finite bounds whose span is finite")),
             qPrintable(panel.statusText()));
}

QTEST_MAIN(OptimisePanelTest)
#include "OptimisePanelTest.moc"
