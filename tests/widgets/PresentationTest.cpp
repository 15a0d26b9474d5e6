// What the editor shows a person (issue 31, items 3-6, 8-10): numbers rounded to the digits they
// have and in display units, the mode animation drawn as the static view, the sweep's default
// range, parameters by their words, the unbalanced wrench along the way the object would move,
// eigenvalue bars that show their ratio, whole evaluations, rigid pads apart from springy ones.
#include "WidgetTestSupport.h"

#include "canvas/ContactItem.h"
#include "canvas/FingerItem.h"
#include "canvas/ObjectItem.h"
#include "canvas/overlays/ModeAnimationOverlay.h"
#include "canvas/overlays/WrenchOverlay.h"
#include "document/ExampleGrasps.h"
#include "document/Units.h"
#include "mechanics/FirstOrderMotion.h"
#include "mechanics/ParameterPath.h"
#include "mechanics/SensitivityRanking.h"
#include "panels/AnalysisPanel.h"
#include "panels/EquilibriumPanel.h"
#include "panels/ParameterPathBox.h"
#include "panels/PropertiesPanel.h"
#include "panels/ValueField.h"
#include "panels/optimise/OptimisePanel.h"
#include "panels/plots/EigenvaluePlot.h"
#include "panels/plots/MapPlot.h"
#include "panels/plots/SweepPlot.h"
#include "presentation/AnalysisFormat.h"
#include "presentation/ModeAnimator.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <qcustomplot.h>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

namespace {

/// The paper example with 123 g on the object: the contacts no longer carry the load.
Grasp withMass(double kg)
{
    Grasp g = ExampleGrasps::paperExample();
    g.load.mass = kg;
    return g;
}

QImage blank(QSize size = {900, 700})
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    return image;
}

int differingPixels(const QImage& a, const QImage& b)
{
    int n = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            n += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return n;
}

CanvasState stateOf(const GraspCanvas& canvas)
{
    CanvasState state;
    state.view = canvas.view();
    state.palette = CanvasPalette::light();
    state.metresPerNewton = 0.01;
    return state;
}

/// The grasp as the canvas draws it at rest, by its own items: outline, fingers, contacts, frame.
void paintStatic(QPainter& p, const CanvasState& state, const Grasp& g)
{
    ObjectItem object;
    object.syncWithModel(g);
    object.paintOutline(p, state);
    std::vector<FingerItem> fingers(g.fingers.size());
    for (std::size_t i = 0; i < g.fingers.size(); ++i) {
        fingers[i].syncWithModel(g.fingers[i], static_cast<int>(i));
        fingers[i].paint(p, state);
    }
    for (std::size_t i = 0; i < g.fingers.size(); ++i) {
        const Finger& f = g.fingers[i];
        const FingerFrames& frames = fingers[i].frames();
        const int fi = static_cast<int>(i);
        for (std::size_t k = 0; k < f.baseContacts.size(); ++k) {
            ContactItem c;
            c.syncWithModel(f.baseContacts[k], frames.baseContacts[k],
                            GraspRef::contactRef(fi, -1, static_cast<int>(k)));
            c.paint(p, state, state.metresPerNewton);
        }
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            for (std::size_t k = 0; k < f.joints[j].link.contacts.size(); ++k) {
                ContactItem c;
                c.syncWithModel(f.joints[j].link.contacts[k], frames.linkContacts[j][k],
                                GraspRef::contactRef(fi, static_cast<int>(j), static_cast<int>(k)));
                c.paint(p, state, state.metresPerNewton);
            }
        }
    }
    object.paintFrame(p, state);
}

} // namespace

class PresentationTest : public QObject {
    Q_OBJECT
private slots:
    void numbersInWordsAreRoundedToTheDigitsTheyHave();
    void theVerdictsReasonGivesTheWrenchRoundedInDisplayUnits();
    void refusedValuesAreToldInTheFieldsUnits();
    void theAnimationAtAmplitudeZeroDrawsAsTheStaticView();
    void theSweepStartsRoundTheCurrentValueInDisplayUnits();
    void parameterListsUseTheSensitivityTablesWords();
    void theUnbalancedWrenchPointsWhereTheObjectWouldMove();
    void notInEquilibriumPointsToBalanceForces();
    void weakGraspsNameTheirFix();
    void eigenvalueBarsShowTheirRatio();
    void theOptimiseAxisCountsWholeEvaluations();
    void rigidPadsAreDrawnApartFromSpringyOnes();
};

void PresentationTest::numbersInWordsAreRoundedToTheDigitsTheyHave()
{
    // Below what the analysis resolves: 0; above it, the digits value / resolution holds (at most 6).
    QCOMPARE(AnalysisFormat::measured(-8.881784197001252e-16, 1e-14), QStringLiteral("0"));
    QCOMPARE(AnalysisFormat::measured(1.2066299999999996, 1e-14), QStringLiteral("1.20663"));
    QCOMPARE(AnalysisFormat::measured(-30.000000000000023, 1e-11), QStringLiteral("-30"));
    QCOMPARE(AnalysisFormat::measured(1.2345, 0.01), QStringLiteral("1.2"));
    QCOMPARE(AnalysisFormat::measured(2.5e-7, 0.0), QStringLiteral("2.5e-7"));
    // Any other sentence: numbers of more than six digits rounded to six, the rest as written.
    QCOMPARE(AnalysisFormat::roundNumbers(QStringLiteral("-0.030000000000000023 Nm")), QStringLiteral("-0.03 Nm"));
    QCOMPARE(AnalysisFormat::roundNumbers(QStringLiteral("(-8.881784197001252e-16 N, 1.2066299999999996 N)")),
             QStringLiteral("(-8.88178e-16 N, 1.20663 N)"));
    QCOMPARE(AnalysisFormat::roundNumbers(QStringLiteral("fingers[10].joints[0]: lambda_1 = 0.0064, 1e6 kg.")),
             QStringLiteral("fingers[10].joints[0]: lambda_1 = 0.0064, 1e6 kg."));
}

void PresentationTest::theVerdictsReasonGivesTheWrenchRoundedInDisplayUnits()
{
    GraspDocument doc;
    doc.reset(withMass(0.123)); // 123 g: G^fs_y is m g = 1.2066299999999996 N in double
    const Analysis& a = doc.analysis();
    QCOMPARE(a.verdict, Verdict::NotInEquilibrium);
    // The core's sentence has every digit of a double (the moment's rounding, -1.3877787807814457e-17 Nm).
    QVERIFY2(QString::fromStdString(a.reason).contains(QStringLiteral("e-17 Nm")), a.reason.c_str());
    AnalysisPanel panel(&doc);
    auto* reason = panel.findChild<QLabel*>(QStringLiteral("verdictReason"));
    QVERIFY(reason != nullptr);
    QCOMPARE(reason->text(), QStringLiteral("G^fs = (0 N, 1.20663 N, 0 N·mm) is not zero: the contact forces do not "
                                            "balance the load\nBalance Forces (Ctrl+B) finds contact forces that "
                                            "carry the load."));
    // The Equilibrium dock's residual likewise (it read "0, 1.21 N; -1.39e-14 N·mm").
    EquilibriumPanel equilibrium(&doc);
    auto* residual = equilibrium.findChild<QLabel*>(QStringLiteral("residualWrench"));
    QVERIFY(residual != nullptr);
    QVERIFY2(residual->text().contains(QStringLiteral(">0, 1.20663 N; 0 N·mm<")), qPrintable(residual->text()));
    // A moment in N·mm, rounded: the centre of mass 25 mm to the side.
    Grasp g = withMass(0.123);
    g.load.centreOfMass = Eigen::Vector2d(0.025, 0.0);
    doc.reset(g);
    doc.recomputeNow();
    QVERIFY2(reason->text().startsWith(QStringLiteral("G^fs = (0 N, 1.20663 N, 30.1657 N·mm) is not zero")),
             qPrintable(reason->text()));
}

void PresentationTest::refusedValuesAreToldInTheFieldsUnits()
{
    QCOMPARE(AnalysisFormat::inDisplayUnits(QStringLiteral("fingers[0].joints[0].length: expected a number >= 0 m, "
                                                           "got -0.005"),
                                            QStringLiteral("mm"), 1e3),
             QStringLiteral("fingers[0].joints[0].length: expected a number >= 0 mm, got -5 mm"));
    QCOMPARE(AnalysisFormat::inDisplayUnits(QStringLiteral("object.mass: expected a mass from 0 to 1e6 kg, got -0.1"),
                                            QStringLiteral("g"), 1e3),
             QStringLiteral("object.mass: expected a mass from 0 to 1e9 g, got -100 g"));
    // A message about another quantity keeps its own units.
    const QString kappa = QStringLiteral("kappa_o + kappa_f must be > 0 1/m, got -250 + 200 1/m");
    QCOMPARE(AnalysisFormat::inDisplayUnits(kappa, QStringLiteral("mm"), 1e3), kappa);

    // In the editor: -5 typed into a link length (mm), -100 into the mass (g).
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    PropertiesPanel panel(&doc);
    panel.show();
    doc.setSelection(GraspRef::jointRef(0, 0));
    auto* length = panel.findChild<ValueField*>(QStringLiteral("length"));
    QVERIFY(length != nullptr && length->isVisibleTo(&panel));
    length->spinBox()->setValue(-5.0);
    QCOMPARE(panel.message(), QStringLiteral("fingers[0].joints[0].length: expected a number >= 0 mm, got -5 mm"));
    doc.setSelection({});
    auto* mass = panel.findChild<ValueField*>(QStringLiteral("loadMass"));
    QVERIFY(mass != nullptr && mass->isVisibleTo(&panel));
    mass->spinBox()->setValue(-100.0);
    QCOMPARE(panel.message(), QStringLiteral("object.mass: expected a mass from 0 to 1e9 g, got -100 g"));
    QCOMPARE(doc.undoStack()->count(), 0);
}

void PresentationTest::theAnimationAtAmplitudeZeroDrawsAsTheStaticView()
{
    for (const char* name : {"paper-example", "three-finger-disc"}) {
        GraspDocument doc;
        QString error;
        QVERIFY2(
            doc.load(QStringLiteral(PREHENSILE_SOURCE_DIR "/projects/%1.grasp.json").arg(QLatin1String(name)), &error),
            qPrintable(error));
        GraspCanvas canvas(&doc);
        canvas.resize(900, 700);
        canvas.fitToView();
        const CanvasState state = stateOf(canvas);
        ModeAnimator animator(&doc);
        ModeAnimationOverlay overlay(&doc, &animator);
        animator.setAmplitude(0.0);
        animator.step(); // a frame away from phase 0, of a motion of size 0
        QVERIFY(animator.placement().has_value());
        QImage still = blank();
        QImage frame = blank();
        {
            QPainter p(&still);
            p.setRenderHint(QPainter::Antialiasing);
            paintStatic(p, state, doc.grasp());
        }
        {
            QPainter p(&frame);
            p.setRenderHint(QPainter::Antialiasing);
            overlay.paintGrasp(p, state);
        }
        QCOMPARE(differingPixels(still, frame), 0);
        // And at amplitude 3 mm the frame moves.
        animator.setAmplitude(0.003);
        animator.setPhase(std::numbers::pi / 2.0);
        QImage moved = blank();
        {
            QPainter p(&moved);
            p.setRenderHint(QPainter::Antialiasing);
            overlay.paintGrasp(p, state);
        }
        QVERIFY(differingPixels(still, moved) > 500);
    }
}

void PresentationTest::theSweepStartsRoundTheCurrentValueInDisplayUnits()
{
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    doc.recomputeNow();
    SweepPlot sweep(&doc);
    auto* path = sweep.findChild<ParameterPathBox*>(QStringLiteral("sweepPath"));
    QVERIFY(path != nullptr);
    const QList<QDoubleSpinBox*> boxes = sweep.findChildren<QDoubleSpinBox*>();
    QCOMPARE(boxes.size(), 2);
    // The first parameter (a kappa_o, 1/m): half to twice its value, not 0 to 300.
    Grasp copy = doc.grasp();
    const double kappa = resolveParameter(copy, path->path().toStdString()).ref.value();
    QVERIFY(path->path().endsWith(QStringLiteral("kappa_o")));
    QVERIFY2(std::abs(boxes[0]->value() - 0.5 * kappa) < 1e-6 && std::abs(boxes[1]->value() - 2.0 * kappa) < 1e-6,
             qPrintable(QStringLiteral("%1 to %2 for %3").arg(boxes[0]->value()).arg(boxes[1]->value()).arg(kappa)));
    // object.pose.x, in mm round its value: half the object's size either side.
    const int at = path->findData(QStringLiteral("object.pose.x"));
    QVERIFY(at >= 0);
    path->setCurrentIndex(at);
    emit path->activated(at);
    QCOMPARE(sweep.displayUnit(), QStringLiteral("mm"));
    QCOMPARE(boxes[0]->suffix(), QStringLiteral(" mm"));
    const double x = doc.grasp().objectPose.x;
    const double half = std::max(0.5 * objectSize(doc.grasp()), 1e-3);
    QVERIFY(std::abs(boxes[0]->value() - toMm(x - half)) < 1e-6);
    QVERIFY(std::abs(boxes[1]->value() - toMm(x + half)) < 1e-6);
    QVERIFY(std::abs(sweep.from() - (x - half)) < 1e-9 && std::abs(sweep.to() - (x + half)) < 1e-9);
    QVERIFY(half < 0.1); // mm round the object, not 300 m
    // The axis is in mm too.
    sweep.setSweep(QStringLiteral("object.pose.x"), x - 0.002, x + 0.002, 21);
    sweep.run();
    QTRY_VERIFY_WITH_TIMEOUT(!sweep.result().points.empty(), 5000);
    QTRY_VERIFY(sweep.plot()->xAxis->label().endsWith(QStringLiteral("(mm)")));
    QVERIFY(std::abs(sweep.plot()->xAxis->range().upper - toMm(x + 0.002)) < 1e-6);
    QCOMPARE(sweep.plot()->xAxis->label(), QStringLiteral("object: x (mm)"));
}

void PresentationTest::parameterListsUseTheSensitivityTablesWords()
{
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    const Grasp& g = doc.grasp();
    const Analysis& a = doc.analysis();
    QVERIFY(!a.sensitivities.empty());
    // One wording: a sensitivity's path reads as the table names it.
    for (const Sensitivity& s : a.sensitivities) {
        QCOMPARE(parameterPathLabel(parameterPath(s), g), parameterLabel(s, g));
    }
    const std::string right = g.fingers[0].name.empty() ? "finger 1" : g.fingers[0].name;
    QCOMPARE(parameterPathLabel("object.pose.x", g), std::string("object: x"));
    QCOMPARE(parameterPathLabel("object.pose.theta", g), std::string("object: θ"));
    QCOMPARE(parameterPathLabel("fingers[0].base.y", g), right + ", base: y");
    QCOMPARE(parameterPathLabel("fingers[0].joints[1].q0", g), right + ", joint 2: q0");
    QCOMPARE(parameterPathLabel("fingers[0].joints[1].contacts[0].normal_force", g), right + ", link 2: normal force");
    QCOMPARE(parameterPathLabel("fingers[7].base.y", g), std::string("fingers[7].base.y")); // no such finger

    // The Map's and the Sweep's lists: words, the path as data and tooltip.
    MapPlot map(&doc);
    SweepPlot sweep(&doc);
    for (auto* box : {map.findChild<ParameterPathBox*>(QStringLiteral("mapXPath")),
                      map.findChild<ParameterPathBox*>(QStringLiteral("mapYPath")),
                      sweep.findChild<ParameterPathBox*>(QStringLiteral("sweepPath"))}) {
        QVERIFY(box != nullptr && box->count() > 3);
        for (int k = 0; k < box->count(); ++k) {
            const QString p = box->itemData(k).toString();
            QCOMPARE(box->itemText(k), QString::fromStdString(parameterPathLabel(p.toStdString(), g)));
            QCOMPARE(box->itemData(k, Qt::ToolTipRole).toString(), p);
            QVERIFY2(!box->itemText(k).contains(QStringLiteral("fingers[")), qPrintable(box->itemText(k)));
        }
        QCOMPARE(box->toolTip(), box->path());
    }
    // The Optimise list and table.
    OptimisePanel optimise(&doc);
    auto* paths = optimise.findChild<ParameterPathBox*>(QStringLiteral("optimisePaths"));
    QVERIFY(paths != nullptr && paths->count() > 0);
    const QString kf = QStringLiteral("fingers[0].joints[1].contacts[0].kappa_f");
    QVERIFY(optimise.addParameter(kf));
    auto* table = optimise.findChild<QTableWidget*>(QStringLiteral("optimiseParameters"));
    QCOMPARE(table->item(0, 0)->text(), QString::fromStdString(right + ", link 2: κ_f"));
    QVERIFY(table->item(0, 0)->toolTip().startsWith(kf));
    QCOMPARE(optimise.parameterPath(0), kf);
}

void PresentationTest::theUnbalancedWrenchPointsWhereTheObjectWouldMove()
{
    GraspDocument doc;
    doc.reset(withMass(0.123));
    doc.recomputeNow();
    QVERIFY(!doc.analysis().inEquilibrium);
    QVERIFY(doc.analysis().wrench.y() > 0.0); // G^fs = dU/deps: up, against the weight
    GraspCanvas canvas(&doc);
    canvas.resize(900, 700);
    canvas.fitToView();
    auto* overlay = static_cast<WrenchOverlay*>(canvas.addOverlay(std::make_unique<WrenchOverlay>(&doc)));
    const QImage image = canvas.grab().toImage();
    const QPointF o = canvas.toPx(Eigen::Vector2d(doc.grasp().objectPose.x, doc.grasp().objectPose.y));
    int above = 0;
    int below = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - 0xc2) < 25 && std::abs(c.green() - 0x18) < 25 && std::abs(c.blue() - 0x5b) < 25 &&
                std::abs(x - o.x()) < 40) {
                if (y < o.y() - 6) {
                    ++above;
                } else if (y > o.y() + 6) {
                    ++below;
                }
            }
        }
    }
    // Down with the weight: the way the object would move.
    QVERIFY2(below > 60 && above < below / 5, qPrintable(QStringLiteral("above %1, below %2").arg(above).arg(below)));
    QCOMPARE(overlay->legend(), QStringLiteral("Unbalanced, the object is pushed: 0, -1.20663 N   0 N·mm  (−G^fs)"));
}

void PresentationTest::notInEquilibriumPointsToBalanceForces()
{
    MainWindow window;
    window.files()->setInteractive(false);
    window.document()->reset(withMass(0.123));
    window.document()->recomputeNow();
    auto* verdict = window.findChild<QLabel*>(QStringLiteral("statusVerdict"));
    QVERIFY(verdict != nullptr);
    QVERIFY2(verdict->text().contains(QStringLiteral("Balance Forces: Ctrl+B")), qPrintable(verdict->text()));
    auto* balance = window.findChild<QAction*>(QStringLiteral("balanceForcesAction"));
    QVERIFY(balance != nullptr);
    QCOMPARE(balance->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_B));
    balance->trigger();
    window.document()->recomputeNow();
    QVERIFY(window.document()->analysis().inEquilibrium);
    QCOMPARE(window.document()->undoStack()->count(), 1);
    QVERIFY2(!verdict->text().contains(QStringLiteral("Ctrl+B")), qPrintable(verdict->text()));
}

// The hints of core/quality/GraspHints, in the editor's words: the banner's reason gives them in
// full, the status bar the first in a few words (all of them in its tooltip).
void PresentationTest::weakGraspsNameTheirFix()
{
    MainWindow window;
    window.files()->setInteractive(false);
    QString error;
    QVERIFY2(
        window.document()->load(QStringLiteral(PREHENSILE_SOURCE_DIR "/projects/three-finger-disc.grasp.json"), &error),
        qPrintable(error));
    window.document()->recomputeNow();
    QCOMPARE(window.document()->analysis().verdict, Verdict::Marginal);
    auto* reason = window.findChild<QLabel*>(QStringLiteral("verdictReason"));
    auto* verdict = window.findChild<QLabel*>(QStringLiteral("statusVerdict"));
    QVERIFY(reason != nullptr && verdict != nullptr);
    QVERIFY2(reason->text().contains(
                 QStringLiteral("Hint: turns freely about the circle's centre: make contacts roll or stick")),
             qPrintable(reason->text()));
    QVERIFY2(reason->toolTip().contains(QStringLiteral("every normal passes through the circle's centre")),
             qPrintable(reason->toolTip()));
    QVERIFY2(reason->toolTip().contains(QStringLiteral("rolling or sticking")), qPrintable(reason->toolTip()));
    QVERIFY2(reason->toolTip().contains(QStringLiteral("Contact model")), qPrintable(reason->toolTip()));
    QVERIFY2(verdict->text().contains(QStringLiteral("turns freely about the circle's centre")),
             qPrintable(verdict->text()));
    QVERIFY2(verdict->toolTip().contains(QStringLiteral("the circle's centre")), qPrintable(verdict->toolTip()));

    // Unstable: the parameter by the Sensitivities table's name, and which way.
    QVERIFY2(
        window.document()->load(QStringLiteral(PREHENSILE_SOURCE_DIR "/projects/unstable-squeeze.grasp.json"), &error),
        qPrintable(error));
    window.document()->recomputeNow();
    QCOMPARE(window.document()->analysis().verdict, Verdict::Unstable);
    QVERIFY2(reason->text().contains(QStringLiteral("Hint: lower left, link 2: κ_o to raise λ_1; or, of the "
                                                    "hand's own, raise left, link 2: surface stiffness y")),
             qPrintable(reason->text()));
    QVERIFY2(reason->toolTip().contains(QStringLiteral("left, link 2: κ_o, the object's curvature")),
             qPrintable(reason->toolTip()));
    QVERIFY2(reason->toolTip().contains(QStringLiteral("the Sensitivities table ranks them all")),
             qPrintable(reason->toolTip()));
    QVERIFY2(verdict->text().contains(QStringLiteral("lower left, link 2: κ_o")), qPrintable(verdict->text()));
}

void PresentationTest::eigenvalueBarsShowTheirRatio()
{
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    const Analysis& a = doc.analysis();
    // lambda_1 = 0.0064 Nm/rad, five decades below lambda_2 and lambda_3 (620 and 630 N/m).
    QVERIFY(std::abs(a.eigenvalues(1)) > 1e4 * std::abs(a.eigenvalues(0)));
    EigenvaluePlot bars(&doc);
    bars.resize(420, 320);
    bars.grab(); // lays the plot out at its size
    bars.plot()->replot();
    double height[3];
    for (int p = 0; p < 3; ++p) {
        QCPAxis* axis = bars.axisOf(p);
        height[p] = axis->coordToPixel(axis->range().lower) - axis->coordToPixel(std::abs(a.eigenvalues(p)));
    }
    const QString shown = QStringLiteral("%1 %2 %3").arg(height[0]).arg(height[1]).arg(height[2]);
    // The smallest draws the shortest bar by far, two close ones close bars, and a decade is as
    // tall on both axes: the heights show the ratios.
    QVERIFY2(height[0] > 0.0 && height[1] > height[0] + 50.0, qPrintable(shown));
    QVERIFY2(std::abs(height[2] - height[1]) < 3.0, qPrintable(shown));
    const double decade01 = (height[1] - height[0]) / std::log10(std::abs(a.eigenvalues(1) / a.eigenvalues(0)));
    const double decade02 = (height[2] - height[0]) / std::log10(std::abs(a.eigenvalues(2) / a.eigenvalues(0)));
    QVERIFY2(std::abs(decade01 - decade02) < 1.0, qPrintable(shown));
    QVERIFY(bars.plot()->yAxis->label().contains(QStringLiteral("log")));
    QVERIFY(bars.plot()->yAxis2->label().contains(QStringLiteral("log")));
}

void PresentationTest::theOptimiseAxisCountsWholeEvaluations()
{
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    OptimisePanel panel(&doc);
    panel.resize(400, 500);
    auto* plot = panel.findChild<QCustomPlot*>();
    QVERIFY(plot != nullptr);
    for (const double upper : {1.04, 2.04, 3.5, 40.0}) {
        plot->xAxis->setRange(-0.04, upper);
        plot->replot();
        const QVector<double> ticks = plot->xAxis->tickVector();
        QVERIFY(!ticks.isEmpty());
        for (const double t : ticks) {
            QVERIFY2(t == std::round(t), qPrintable(QString::number(t)));
        }
    }
}

void PresentationTest::rigidPadsAreDrawnApartFromSpringyOnes()
{
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    GraspCanvas canvas(&doc);
    canvas.resize(900, 700);
    canvas.fitToView();
    const CanvasState state = stateOf(canvas);
    Finger springy = doc.grasp().fingers[0];
    QVERIFY(!springy.joints.empty() && !springy.joints[0].link.contacts.empty());
    springy.joints[0].link.contacts[0].rigid = {false, false, false};
    Finger rigid = springy;
    rigid.joints[0].link.contacts[0].rigid = {true, false, false};
    QImage a = blank();
    QImage b = blank();
    for (auto [image, finger] : {std::pair{&a, &springy}, std::pair{&b, &rigid}}) {
        FingerItem item;
        item.syncWithModel(*finger, 0);
        QPainter p(image);
        p.setRenderHint(QPainter::Antialiasing);
        item.paint(p, state);
    }
    QVERIFY2(differingPixels(a, b) > 30, qPrintable(QString::number(differingPixels(a, b))));
}

QTEST_MAIN(PresentationTest)
#include "PresentationTest.moc"
