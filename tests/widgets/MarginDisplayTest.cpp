// The load margin in the editor (issue 31, item 27): the full model's figure, computed on a worker
// thread, beside the linear one; "computing" until it is there, never the linear figure alone as
// the margin; a result of an older grasp never shown as current; both curves in the polar plot.
#include "WidgetTestSupport.h"

#include "panels/AnalysisPanel.h"
#include "panels/optimise/OptimisePanel.h"
#include "panels/plots/FullMarginRunner.h"
#include "panels/plots/MarginPlot.h"
#include "panels/plots/PlotsPanel.h"
#include "quality/FullLoadMargin.h"

#include <QComboBox>
#include <QTabWidget>
#include <QTest>
#include <cmath>
#include <qcustomplot.h>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

class MarginDisplayTest : public QObject {
    Q_OBJECT
private slots:
    void theLineShowsTheFullModelBesideTheLinearOne();
    void aResultOfAnOlderGraspIsNeverShown();
    void thePolarPlotDrawsBothCurves();
    void theMapAndTheOptimiserSayTheirMarginIsTheLinearModels();
};

namespace {

void loadPaperExample(GraspDocument& doc)
{
    QString error;
    QVERIFY2(doc.load(paperExamplePath(), &error), qPrintable(error));
    doc.recomputeNow();
}

FullLoadMargin fullMarginOf(GraspDocument& doc)
{
    const Analysis& a = doc.analysis();
    return fullLoadMargin(doc.grasp(), a, loadMargin(doc.grasp(), a, 360));
}

} // namespace

void MarginDisplayTest::theLineShowsTheFullModelBesideTheLinearOne()
{
    GraspDocument doc;
    loadPaperExample(doc);
    AnalysisPanel panel(&doc);
    // Before the worker has answered: computing, with the linear figure labelled as such.
    QVERIFY2(panel.marginText().startsWith(QStringLiteral("Load margin: computing the full model")),
             qPrintable(panel.marginText()));
    QVERIFY(panel.marginText().contains(QStringLiteral("linear 2.37 N")));
    QVERIFY(!panel.marginText().startsWith(QStringLiteral("Load margin 2.37")));
    QTRY_COMPARE_WITH_TIMEOUT(FullMarginRunner::of(&doc)->state(), FullMarginRunner::State::Current, 10000);
    QVERIFY2(
        panel.marginText() ==
            QStringLiteral("Load margin 0.524 N towards 300° (full model: loses stable equilibrium) · linear 2.37 N"),
        qPrintable(panel.marginText()));
    QVERIFY(panel.findChild<QWidget*>(QStringLiteral("loadMargin"))->toolTip().contains(QStringLiteral("N·mm")));
    // A grasp that is not stable has no margin of either model.
    Grasp g = doc.grasp();
    g.fingers[0].joints[0].link.contacts[0].normalForce = 3.0;
    doc.reset(g);
    doc.recomputeNow();
    QCOMPARE(FullMarginRunner::of(&doc)->state(), FullMarginRunner::State::None);
    QVERIFY2(panel.marginText().contains(QStringLiteral("none (the grasp is not in equilibrium)")),
             qPrintable(panel.marginText()));
}

void MarginDisplayTest::aResultOfAnOlderGraspIsNeverShown()
{
    GraspDocument doc;
    loadPaperExample(doc);
    FullMarginRunner* runner = FullMarginRunner::of(&doc);
    runner->setPause(0);
    AnalysisPanel panel(&doc);
    QTRY_COMPARE_WITH_TIMEOUT(runner->state(), FullMarginRunner::State::Current, 10000);
    const QString before = panel.marginText();
    // Squeeze less: every force 0.8 of what it was, so the margins change. At once the figure is gone.
    Grasp g = doc.grasp();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            for (Contact& c : j.link.contacts) {
                c.normalForce *= 0.8;
            }
        }
    }
    doc.reset(g);
    doc.recomputeNow();
    QCOMPARE(runner->state(), FullMarginRunner::State::Computing);
    QVERIFY2(panel.marginText().startsWith(QStringLiteral("Load margin: computing")), qPrintable(panel.marginText()));
    // Change it again while the worker runs on the first change: only the last one's result shows.
    QTest::qWait(5);
    g.fingers[0].joints[1].stiffness *= 1.3;
    doc.reset(g);
    doc.recomputeNow();
    QCOMPARE(runner->state(), FullMarginRunner::State::Computing);
    QTRY_COMPARE_WITH_TIMEOUT(runner->state(), FullMarginRunner::State::Current, 10000);
    runner->wait();
    QCoreApplication::processEvents();
    const FullLoadMargin expected = fullMarginOf(doc);
    QCOMPARE(runner->result().weakest.margin, expected.weakest.margin);
    QCOMPARE(runner->result().weakest.angle, expected.weakest.angle);
    QVERIFY(panel.marginText() != before);
    QVERIFY2(panel.marginText().startsWith(
                 QStringLiteral("Load margin %1 N").arg(QString::number(expected.weakest.margin, 'g', 3))),
             qPrintable(panel.marginText()));
}

void MarginDisplayTest::thePolarPlotDrawsBothCurves()
{
    GraspDocument doc;
    loadPaperExample(doc);
    PlotsPanel panel(&doc);
    panel.resize(600, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.tabs()->setCurrentWidget(panel.margin());
    QTRY_COMPARE(panel.margin()->pointCount(), 361); // the linear model, 360 directions, closed
    QVERIFY2(panel.margin()->titleText().startsWith(QStringLiteral("Load margin: computing the full model")),
             qPrintable(panel.margin()->titleText()));
    QCOMPARE(panel.margin()->fullPointCount(), 0);
    const FullLoadMargin expected = fullMarginOf(doc);
    QTRY_COMPARE_WITH_TIMEOUT(panel.margin()->fullPointCount(), static_cast<int>(expected.forces.size()) + 1, 10000);
    auto* full = qobject_cast<QCPCurve*>(panel.margin()->plot()->plottable(1));
    QVERIFY(full != nullptr);
    for (std::size_t k = 0; k < expected.forces.size(); ++k) {
        const QCPCurveData& p = *(full->data()->at(static_cast<int>(k)));
        const FullMarginDirection& d = expected.forces[k];
        QVERIFY(std::abs(p.key - d.margin * std::cos(d.angle)) < 1e-12);
        QVERIFY(std::abs(p.value - d.margin * std::sin(d.angle)) < 1e-12);
    }
    QVERIFY2(panel.margin()->titleText() ==
                 QStringLiteral("Load margin 0.524 N towards 300° (full model: loses stable equilibrium)\n"
                                "moments 0.487 N·mm ⟲, 0.487 N·mm ⟳ · linear 2.37 N towards 221°"),
             qPrintable(panel.margin()->titleText()));
}

void MarginDisplayTest::theMapAndTheOptimiserSayTheirMarginIsTheLinearModels()
{
    // Their margin is loadMargin's (the full model is too slow for a map's every point): the
    // quantity and the objective say which model it is, never "Load margin" alone.
    GraspDocument doc;
    loadPaperExample(doc);
    PlotsPanel plots(&doc);
    OptimisePanel optimise(&doc);
    for (QWidget* w : {static_cast<QWidget*>(&plots), static_cast<QWidget*>(&optimise)}) {
        int found = 0;
        for (QComboBox* box : w->findChildren<QComboBox*>()) {
            for (int i = 0; i < box->count(); ++i) {
                QVERIFY2(box->itemText(i) != QStringLiteral("Load margin"), qPrintable(box->itemText(i)));
                found += box->itemText(i) == QStringLiteral("Load margin (linear model)") ? 1 : 0;
            }
        }
        QCOMPARE(found, 1);
    }
}

QTEST_MAIN(MarginDisplayTest)
#include "MarginDisplayTest.moc"
