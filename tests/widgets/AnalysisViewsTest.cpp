// The views of issues 4 and 5: the eigenmode animation, sensitivity arrows, plots and their
// export, live layout checks, and the equilibrium edits (balance, snap) as single undo steps.
#include "WidgetTestSupport.h"

#include "canvas/overlays/LayoutOverlay.h"
#include "canvas/overlays/ModeAnimationOverlay.h"
#include "canvas/overlays/SensitivityOverlay.h"
#include "canvas/overlays/WrenchOverlay.h"
#include "commands/BalanceForcesCommand.h"
#include "commands/CloseHandCommand.h"
#include "commands/SnapContactCommand.h"
#include "commands/ValueCommands.h"
#include "document/LayoutChecker.h"
#include "mechanics/FirstOrderMotion.h"
#include "mechanics/SensitivityRanking.h"
#include "panels/ChecksPanel.h"
#include "panels/SensitivityTable.h"
#include "panels/plots/EigenvaluePlot.h"
#include "panels/plots/MapPlot.h"
#include "panels/plots/MapRunner.h"
#include "panels/plots/MarginPlot.h"
#include "panels/plots/ModeEnergyPlot.h"
#include "panels/plots/PlotExport.h"
#include "panels/plots/PlotsPanel.h"
#include "panels/plots/SweepPlot.h"
#include "panels/plots/SweepRunner.h"
#include "presentation/ModeAnimator.h"
#include "quality/LoadMargin.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QSet>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <functional>
#include <numbers>
#include <qcustomplot.h>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

class AnalysisViewsTest : public QObject {
    Q_OBJECT
private slots:
    void animationFirstOrderMotionIsQTimesTheObjectDisplacement();
    void animationFrameDrawsTheMovedGrasp();
    void sensitivityArrowsAreDrawnAndColouredBySign();
    void sensitivityTableIsRankedByRelativeEffectOnTheWeakestEigenvalue();
    void plotsShowTheirDataAndExportPngSvgPdf();
    void sweepRunsOffTheGuiThreadAndShadesTheUnstableRegion();
    void mapRunsOffTheGuiThreadAndAClickMovesTheDesign();
    void aMapPointThatWasNeverAnalysedSaysWhichStepFailed();
    void balanceForcesIsOneUndoStepAndUndoRestoresTheFile();
    void snapContactIsOneUndoStepAndUndoRestoresTheFile();
    void closeHandIsOneUndoStepAndUndoRestoresTheFile();
    void keepingFingersClosedFollowsTheObjectInTheSameUndoStep();
    void theBadgeSaysTheLayoutIsInvalidBeforeTheVerdict();
    void aGestureBackWhereItBeganLeavesNoUndoStep();
    void theChecksListFollowsEveryChangeAndEachRowSelectsThePartItNames();
    void plotsTakeTheDarkTheme();
    void theLoadMarginTabDrawsThePolarCurveOfLoadMargin();
    void impossibleEditsSayWhy();
    void penetrationIsDrawnRedAndClickingTheFindingSelectsItsParts();
};

namespace {

void loadPaperExample(GraspDocument& doc)
{
    QString error;
    QVERIFY2(doc.load(paperExamplePath(), &error), qPrintable(error));
    doc.recomputeNow();
}

/// Pixels of `image` inside `region` for which `pick` holds.
int countPixels(const QImage& image, const QRect& region, const std::function<bool(QColor)>& pick)
{
    int n = 0;
    const QRect r = region.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y) {
        for (int x = r.left(); x <= r.right(); ++x) {
            n += pick(image.pixelColor(x, y)) ? 1 : 0;
        }
    }
    return n;
}

int differingPixels(const QImage& a, const QImage& b)
{
    int n = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y) {
        for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
            n += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return n;
}

bool isRed(QColor c)
{
    return c.red() > 170 && c.green() < 110 && c.blue() < 110;
}

bool isBlue(QColor c)
{
    return c.blue() > 150 && c.red() < 110 && c.blue() - c.green() > 40;
}

QImage grabPlot(QCustomPlot* plot)
{
    plot->resize(640, 420);
    plot->replot();
    return plot->toPixmap(640, 420).toImage();
}

QByteArray savedBytes(GraspDocument& doc, const QString& path)
{
    QString error;
    if (!doc.save(path, &error)) {
        qWarning("%s", qPrintable(error));
        return {};
    }
    return readAll(path);
}

} // namespace

void AnalysisViewsTest::animationFirstOrderMotionIsQTimesTheObjectDisplacement()
{
    GraspDocument doc;
    loadPaperExample(doc);
    ModeAnimator animator(&doc);
    const Analysis& a = doc.analysis();
    QVERIFY(a.valid());
    for (int mode = 0; mode < 3; ++mode) {
        animator.setMode(mode);
        animator.setAmplitude(0.004);
        animator.step(); // active, a quarter of nothing yet: move to the peak
        animator.setPhase(std::numbers::pi / 2.0);
        const Eigen::Vector3d eps = animator.displacement();
        // Along v_p, scaled so that the object's edge (its farthest contact, L from its frame)
        // moves by the amplitude: |(eps_x, eps_y, L eps_zeta)| = a.
        const double L = objectSize(doc.grasp());
        const Eigen::Vector3d v = a.eigenvectors.col(mode);
        QVERIFY(std::abs(eps.normalized().dot(v.normalized())) > 1.0 - 1e-12);
        QVERIFY(std::abs(std::hypot(std::hypot(eps.x(), eps.y()), L * eps.z()) - 0.004) < 1e-15);
        if (mode == 0) {
            // The paper's weakest mode is a rotation: 4 mm at the edge is a visible turn, not the
            // 4 mrad (0.2 degrees) that looked static.
            QVERIFY2(std::abs(eps.z()) > 0.1, qPrintable(QString::number(eps.z())));
        }
        const std::vector<FingerDisplacement> d = animator.fingerDisplacements(eps);
        QCOMPARE(d.size(), a.fingers.size());
        for (std::size_t i = 0; i < d.size(); ++i) {
            // eq. (30): (alpha_i, beta_i) = Q_i^T eps_o
            const Eigen::VectorXd w = a.fingers[i].q.transpose() * eps;
            const auto na = d[i].alpha.size();
            QCOMPARE(na + d[i].beta.size(), w.size());
            QVERIFY((d[i].alpha - w.head(na)).norm() <= 1e-12 * std::max(1.0, w.norm()));
            QVERIFY((d[i].beta - w.tail(d[i].beta.size())).norm() <= 1e-12 * std::max(1.0, w.norm()));
            // The frame drawn has the joints at q0 + beta.
            const auto& placement = animator.placement();
            QVERIFY(placement.has_value());
            const Finger& f = doc.grasp().fingers[i];
            for (std::size_t j = 0; j < f.joints.size(); ++j) {
                QVERIFY(std::abs(placement->fingers[i].jointValues(static_cast<Eigen::Index>(j)) -
                                 (f.joints[j].initialValue + d[i].beta(static_cast<Eigen::Index>(j)))) < 1e-12);
            }
        }
    }
}

void AnalysisViewsTest::animationFrameDrawsTheMovedGrasp()
{
    GraspDocument doc;
    loadPaperExample(doc);
    GraspCanvas canvas(&doc);
    canvas.resize(800, 600);
    canvas.fitToView();
    auto animatorOwner = std::make_unique<ModeAnimator>(&doc);
    ModeAnimator* animator = animatorOwner.get();
    canvas.addOverlay(std::make_unique<ModeAnimationOverlay>(&doc, animator));
    const QImage rest = canvas.grab().toImage();
    animator->setAmplitude(0.004);
    animator->play();
    QVERIFY(animator->playing());
    QTest::qWait(120); // a few 60 fps frames
    animator->pause();
    animator->setPhase(std::numbers::pi / 2.0);
    const QImage moving = canvas.grab().toImage();
    QVERIFY(animator->placement().has_value());
    // The moved frame differs from the rest over a large area and has the mode label top left.
    QVERIFY2(differingPixels(rest, moving) > 5000, "the animated frame looks like the rest pose");
    QVERIFY(countPixels(moving, QRect(12, 12, 200, 20), [](QColor c) { return c.lightness() < 80; }) > 500);
    // The links are drawn where Q_i moves them: the first joint of finger 0 after beta_0.
    const auto& fp = animator->placement()->fingers[0];
    const Eigen::Vector2d linkMid =
        origin(fp.frames.joints[0]) + xAxis(fp.frames.joints[0]) * (0.5 * doc.grasp().fingers[0].joints[0].link.length);
    const QPoint p = pixelOf(canvas, linkMid);
    QVERIFY(countPixels(moving, QRect(p - QPoint(3, 3), QSize(7, 7)),
                        [](QColor c) { return c.saturation() > 40 && c.lightness() < 230; }) > 10);
    animator->stop();
    QVERIFY(!animator->placement().has_value());
    moving.save(QDir::temp().filePath(QStringLiteral("prehensile-animation-test.png")));
}

void AnalysisViewsTest::sensitivityArrowsAreDrawnAndColouredBySign()
{
    GraspDocument doc;
    loadPaperExample(doc);
    GraspCanvas canvas(&doc);
    canvas.resize(800, 600);
    canvas.fitToView();
    auto* overlay = static_cast<SensitivityOverlay*>(canvas.addOverlay(std::make_unique<SensitivityOverlay>(&doc)));
    overlay->setShown(false);
    const QImage without = canvas.grab().toImage();
    overlay->setShown(true);
    const QImage with = canvas.grab().toImage();
    const Analysis& a = doc.analysis();
    QCOMPARE(static_cast<int>(overlay->arrows().size()), static_cast<int>(a.sensitivities.size()));
    QVERIFY2(differingPixels(without, with) > 1500, "no arrows drawn");
    // A kappa_o arrow lowers lambda_min (c = f_x < 0): red pixels appear near its contact.
    int red = countPixels(with, with.rect(), isRed) - countPixels(without, without.rect(), isRed);
    int blue = countPixels(with, with.rect(), isBlue) - countPixels(without, without.rect(), isBlue);
    QVERIFY2(red + blue > 300, qPrintable(QStringLiteral("red %1 blue %2").arg(red).arg(blue)));
    // Hiding a family removes its arrows.
    const std::size_t all = overlay->arrows().size();
    overlay->setFamilyShown(SensitivityFamily::SurfaceStiffness, false);
    QVERIFY(overlay->arrows().size() < all);
    // Hovering the tip of an arrow names the parameter.
    overlay->setFamilyShown(SensitivityFamily::SurfaceStiffness, true);
    CanvasState state;
    state.view = canvas.view();
    const auto& arrow = overlay->arrows().front();
    const QPointF from = canvas.toPx(arrow.anchor);
    const QString tip = overlay->toolTipAt(from, state);
    QVERIFY2(tip.contains(QStringLiteral("fingers[")), qPrintable(tip));
    with.save(QDir::temp().filePath(QStringLiteral("prehensile-arrows-test.png")));

    // Sized relative to the grasp: the longest arrow is 0.3 of the grasp's size on screen (70 px
    // at most), and zoomed out four times every arrow is four times shorter (fixed pixel lengths
    // dwarfed the grasp at low zoom).
    auto lengths = [&](const CanvasState& at) {
        std::vector<double> out;
        for (const auto& arr : overlay->arrows()) {
            const QPointF d = overlay->tipPx(arr, at) - at.view.toPx(arr.anchor);
            out.push_back(std::hypot(d.x(), d.y()));
        }
        return out;
    };
    const std::vector<double> near = lengths(state);
    const double longest = *std::max_element(near.begin(), near.end());
    const double expected = std::min(SensitivityOverlay::maxArrowFraction * overlay->graspSize() * state.view.scale,
                                     SensitivityOverlay::maxArrowPx);
    QVERIFY2(std::abs(longest - expected) < 1e-6 * expected,
             qPrintable(QStringLiteral("%1 against %2").arg(longest).arg(expected)));
    CanvasState far = state;
    far.view.scale = state.view.scale / 4.0;
    const std::vector<double> farther = lengths(far);
    const double farLongest = *std::max_element(farther.begin(), farther.end());
    const double farExpected = std::clamp(SensitivityOverlay::maxArrowFraction * overlay->graspSize() * far.view.scale,
                                          8.0, SensitivityOverlay::maxArrowPx);
    QVERIFY2(std::abs(farLongest - farExpected) < 1e-6 * farExpected,
             qPrintable(QStringLiteral("%1 against %2").arg(farLongest).arg(farExpected)));
    QVERIFY(farLongest < longest);
    for (std::size_t i = 0; i < near.size(); ++i) { // the same proportions at both zooms
        QVERIFY(std::abs(farther[i] * longest - near[i] * farLongest) < 1e-6 * longest * farLongest);
    }
    // The letters never overlap, at either zoom, and most of them find a place.
    for (const CanvasState& at : {state, far}) {
        const std::vector<QRectF> boxes = overlay->labelBoxes(at);
        int placed = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            placed += boxes[i].isNull() ? 0 : 1;
            for (std::size_t j = i + 1; j < boxes.size(); ++j) {
                QVERIFY(boxes[i].isNull() || boxes[j].isNull() || !boxes[i].intersects(boxes[j]));
            }
        }
        QVERIFY2(placed >= static_cast<int>(boxes.size()) / 2, qPrintable(QString::number(placed)));
    }
}

void AnalysisViewsTest::sensitivityTableIsRankedByRelativeEffectOnTheWeakestEigenvalue()
{
    GraspDocument doc;
    loadPaperExample(doc);
    SensitivityTable table(&doc);
    const Analysis& a = doc.analysis();
    QCOMPARE(table.rowCount(), static_cast<int>(a.sensitivities.size()));
    for (int r = 1; r < table.rowCount(); ++r) {
        QVERIFY(std::abs(table.relativeAt(r - 1)) >= std::abs(table.relativeAt(r)));
    }
    // Named in words, the path behind it; the relative sensitivity is (p / lambda_1) d lambda_1 / dp.
    for (int r = 0; r < table.rowCount(); ++r) {
        QVERIFY(table.pathAt(r).startsWith(QStringLiteral("fingers[")));
        QVERIFY2(!table.labelAt(r).contains(QStringLiteral("fingers[")), qPrintable(table.labelAt(r)));
    }
    const Sensitivity* top = nullptr;
    for (const Sensitivity& s : a.sensitivities) {
        if (QString::fromStdString(parameterPath(s)) == table.pathAt(0)) {
            top = &s;
        }
    }
    QVERIFY(top != nullptr);
    const double expected = parameterValue(*top, doc.grasp()) / a.eigenvalues(0) * top->eigenvalueDerivatives(0);
    QCOMPARE(table.relativeAt(0), expected);
}

void AnalysisViewsTest::plotsShowTheirDataAndExportPngSvgPdf()
{
    GraspDocument doc;
    loadPaperExample(doc);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    EigenvaluePlot bars(&doc);
    ModeEnergyPlot energy(&doc);
    energy.refresh();
    QVERIFY2(energy.curve().ok, energy.curve().message.c_str());
    QCOMPARE(static_cast<int>(energy.curve().points.size()), 101);
    for (auto [plot, name] : {std::pair{bars.plot(), "bars"}, std::pair{energy.plot(), "energy"}}) {
        const QImage image = grabPlot(plot);
        const QRect inner = plot->axisRect()->rect().adjusted(2, 2, -2, -2);
        QVERIFY2(countPixels(image, inner, [](QColor c) { return c.saturation() > 80; }) > 800, name);
        image.save(dir.filePath(QStringLiteral("%1-screen.png").arg(QLatin1String(name))));
        for (const char* ext : {"png", "svg", "pdf"}) {
            const QString path = dir.filePath(QStringLiteral("%1.%2").arg(QLatin1String(name), QLatin1String(ext)));
            QString error;
            QVERIFY2(PlotExport::save(plot, path, &error), qPrintable(error));
            QVERIFY(QFileInfo(path).size() > 500);
        }
    }
    // lambda_1 of the paper's grasp is a rotation, 0.0064 Nm/rad beside 620 N/m: on its own linear
    // axis its bar fills most of the plot's height instead of lying flat at zero.
    bars.setLogScale(false);
    QCOMPARE(bars.axisOf(0), bars.plot()->yAxis2);
    QCOMPARE(bars.axisOf(1), bars.plot()->yAxis);
    QCOMPARE(bars.axisOf(2), bars.plot()->yAxis);
    grabPlot(bars.plot());
    const double lambda1 = doc.analysis().eigenvalues(0);
    const double barPx = bars.plot()->yAxis2->coordToPixel(0.0) - bars.plot()->yAxis2->coordToPixel(lambda1);
    QVERIFY2(barPx > 0.6 * bars.plot()->axisRect()->height(), qPrintable(QString::number(barPx)));
    bars.setLogScale(true);
    QVERIFY(countPixels(grabPlot(bars.plot()), bars.plot()->axisRect()->rect(),
                        [](QColor c) { return c.saturation() > 80; }) > 800);
    QString error;
    QVERIFY(!PlotExport::save(bars.plot(), dir.filePath(QStringLiteral("x.bmp")), &error));
    QVERIFY(error.contains(QStringLiteral(".svg")));
}

void AnalysisViewsTest::aMapPointThatWasNeverAnalysedSaysWhichStepFailed()
{
    // An end radius <= 0 gives no outline: those points were never analysed, and the hover line
    // says so rather than calling them degenerate grasps.
    GraspDocument doc;
    loadPaperExample(doc);
    MapPlot map(&doc);
    map.resize(420, 480);
    map.setMap(QStringLiteral("object.outline.radius"), -0.01, 0.02, QStringLiteral("fingers[0].joints[1].stiffness"),
               5.0, 15.0, 4, MapQuantity::LambdaMin);
    map.run();
    QTRY_VERIFY_WITH_TIMEOUT(map.result().ok, 10000);
    const QString refused = map.describe(-0.01, 5.0);
    QVERIFY2(refused.contains(QStringLiteral("outline not valid")), qPrintable(refused));
    QVERIFY2(!refused.contains(QStringLiteral("degenerate")), qPrintable(refused));
    const QString analysed = map.describe(0.02, 15.0);
    QVERIFY2(!analysed.contains(QStringLiteral("outline not valid")), qPrintable(analysed));
}

void AnalysisViewsTest::mapRunsOffTheGuiThreadAndAClickMovesTheDesign()
{
    GraspDocument doc;
    loadPaperExample(doc);
    MapPlot map(&doc);
    map.resize(420, 480);
    const QString x = QStringLiteral("fingers[0].joints[1].contacts[0].kappa_o");
    const QString y = QStringLiteral("fingers[1].joints[1].contacts[0].kappa_o");
    // A long map can be cancelled.
    map.setMap(x, 0.0, 300.0, y, 0.0, 300.0, 1000, MapQuantity::LambdaMin);
    map.run();
    QVERIFY(map.runner()->running());
    map.cancel();
    QVERIFY(!map.runner()->running());
    map.setMap(x, 0.0, 300.0, y, 0.0, 300.0, 31, MapQuantity::LambdaMin);
    map.run();
    QTRY_VERIFY_WITH_TIMEOUT(map.result().ok, 10000);
    const StabilityMap& m = map.result();
    QCOMPARE(m.currentX, 100.0);
    // A point equals analyze() of the grasp with both values set.
    Grasp g = doc.grasp();
    g.fingers[0].joints[1].link.contacts[0].kappaObject = m.x.at(20);
    g.fingers[1].joints[1].link.contacts[0].kappaObject = m.y.at(5);
    QCOMPARE(m.values(5, 20), analyze(g, AnalysisOptions{.sensitivities = false, .tolerances = {}}).eigenvalues(0));
    // Both signs are on the map (red where lambda_min < 0, blue where > 0) and the contour between.
    QVERIFY(!zeroContour(m).empty());
    const QImage image = grabPlot(map.plot());
    image.save(QDir::temp().filePath(QStringLiteral("prehensile-map-test.png")));
    const QRect inner = map.plot()->axisRect()->rect().adjusted(2, 2, -2, -2);
    QVERIFY(countPixels(image, inner, [](QColor c) { return c.red() > 150 && c.blue() < 120 && c.green() < 120; }) >
            500);
    QVERIFY(countPixels(image, inner, [](QColor c) { return c.blue() > 150 && c.red() < 120; }) > 500);
    QVERIFY(map.describe(100.0, 100.0).contains(QStringLiteral("stable")));
    QVERIFY(map.describe(400.0, 100.0).isEmpty()); // off the map
    // Exported like the other plots: PNG, SVG and PDF, each holding the drawn map.
    QTemporaryDir dir;
    for (const char* ext : {"png", "svg", "pdf"}) {
        const QString path = dir.filePath(QStringLiteral("map.%1").arg(QLatin1String(ext)));
        QString error;
        QVERIFY2(PlotExport::save(map.plot(), path, &error), qPrintable(error));
        QVERIFY2(QFileInfo(path).size() > 2000, ext);
    }
    const QImage exported(dir.filePath(QStringLiteral("map.png")));
    QVERIFY(countPixels(exported, exported.rect(),
                        [](QColor c) { return c.red() > 150 && c.blue() < 120 && c.green() < 120; }) > 500);
    // A click moves the design there, one undo step.
    QVERIFY(map.moveDesignTo(250.0, 40.0));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.grasp().fingers[0].joints[1].link.contacts[0].kappaObject, 250.0);
    QCOMPARE(doc.grasp().fingers[1].joints[1].link.contacts[0].kappaObject, 40.0);
    doc.undoStack()->undo();
    QCOMPARE(doc.grasp().fingers[0].joints[1].link.contacts[0].kappaObject, 100.0);
    // A value the grasp refuses (kappa_o + kappa_f <= 0) moves nothing.
    QVERIFY(!map.moveDesignTo(-250.0, 40.0));
    QCOMPARE(doc.undoStack()->count(), 1);
    map.runner()->wait();
}

void AnalysisViewsTest::sweepRunsOffTheGuiThreadAndShadesTheUnstableRegion()
{
    GraspDocument doc;
    loadPaperExample(doc);
    SweepPlot sweep(&doc);
    const QString path = QStringLiteral("fingers[0].joints[0].contacts[0].kappa_o");
    // A long sweep can be cancelled.
    sweep.setSweep(path, 0.0, 300.0, 200000);
    sweep.run();
    QVERIFY(sweep.runner()->running());
    sweep.cancel();
    QVERIFY(!sweep.runner()->running());
    // kappa_o of one contact from 0 to 3000 1/m: stability is lost on the way (kappa_o lowers lambda_min).
    sweep.setSweep(path, 0.0, 3000.0, 301);
    sweep.run();
    QTRY_VERIFY_WITH_TIMEOUT(!sweep.result().points.empty(), 10000);
    const SweepResult& r = sweep.result();
    QVERIFY(r.ok);
    QCOMPARE(static_cast<int>(r.points.size()), 301);
    QCOMPARE(r.currentValue, 100.0);
    // Each point equals analyze() of the grasp with the value set.
    Grasp g = doc.grasp();
    g.fingers[0].joints[0].link.contacts[0].kappaObject = r.points[150].value;
    const Analysis direct = analyze(g, AnalysisOptions{.sensitivities = false, .tolerances = {}});
    QVERIFY((direct.eigenvalues - r.points[150].eigenvalues).norm() <= 1e-9 * direct.eigenvalues.norm());
    const QImage image = grabPlot(sweep.plot());
    const QRect inner = sweep.plot()->axisRect()->rect().adjusted(2, 2, -2, -2);
    QVERIFY(countPixels(image, inner, [](QColor c) { return c.saturation() > 80; }) > 800);
    // Stability is lost on the way (kappa_o lowers lambda_1): the crossing is found and the
    // region beyond it shaded, pale red pixels where lambda_1 < 0.
    QVERIFY(!r.zeroCrossings.empty());
    QVERIFY(countPixels(image, inner, [](QColor c) {
                return c.red() > 230 && c.green() < 235 && c.green() > 170 && c.blue() > 170 && c.blue() < 235;
            }) > 1000);
    // lambda_1 has its own axis, ranged from its own values with 0 in view.
    QCOMPARE(sweep.plot()->graph(0)->valueAxis(), sweep.plot()->yAxis2);
    double lo1 = 0.0;
    double hi1 = 0.0;
    for (const SweepPoint& pt : r.points) {
        if (pt.valid) {
            lo1 = std::min(lo1, pt.eigenvalues(0));
            hi1 = std::max(hi1, pt.eigenvalues(0));
        }
    }
    const QCPRange range1 = sweep.plot()->yAxis2->range();
    QVERIFY(range1.lower <= lo1 && range1.upper >= hi1);
    QVERIFY(range1.size() <= 1.2 * (hi1 - lo1));

    image.save(QDir::temp().filePath(QStringLiteral("prehensile-sweep-test.png")));
}

void AnalysisViewsTest::balanceForcesIsOneUndoStepAndUndoRestoresTheFile()
{
    QTemporaryDir dir;
    GraspDocument doc;
    loadPaperExample(doc);
    const GraspRef c0 = GraspRef::contactRef(0, 0, 0);
    Contact perturbed = doc.contact(c0);
    perturbed.normalForce = 3.1;
    doc.undoStack()->push(editContactCommand(&doc, c0, doc.contact(c0), perturbed).release());
    doc.recomputeNow();
    QVERIFY(!doc.analysis().inEquilibrium);
    const QByteArray before = savedBytes(doc, dir.filePath(QStringLiteral("before.grasp.json")));
    QVERIFY(!before.isEmpty());
    const int count = doc.undoStack()->count();
    QString why;
    auto command = BalanceForcesCommand::create(&doc, 0.5, &why);
    QVERIFY2(command != nullptr, qPrintable(why));
    doc.undoStack()->push(command.release());
    QCOMPARE(doc.undoStack()->count(), count + 1);
    doc.recomputeNow();
    QVERIFY(doc.analysis().inEquilibrium);
    QVERIFY(doc.analysis().wrench.norm() < 1e-9);
    doc.undoStack()->undo();
    QCOMPARE(savedBytes(doc, dir.filePath(QStringLiteral("after.grasp.json"))), before);
}

void AnalysisViewsTest::snapContactIsOneUndoStepAndUndoRestoresTheFile()
{
    QTemporaryDir dir;
    GraspDocument doc;
    loadPaperExample(doc);
    const GraspRef c0 = GraspRef::contactRef(0, 1, 0);
    Contact moved = doc.contact(c0);
    moved.position += 0.002;
    doc.undoStack()->push(editContactCommand(&doc, c0, doc.contact(c0), moved).release());
    const QByteArray before = savedBytes(doc, dir.filePath(QStringLiteral("before.grasp.json")));
    const int count = doc.undoStack()->count();
    QString why;
    auto command = SnapContactCommand::create(&doc, c0, &why);
    QVERIFY2(command != nullptr, qPrintable(why));
    doc.undoStack()->push(command.release());
    QCOMPARE(doc.undoStack()->count(), count + 1);
    // Snapped: no contact-gap finding for that contact.
    LayoutChecker checker(&doc);
    for (const LayoutFinding& f : checker.findings()) {
        QVERIFY2(f.kind != FindingKind::ContactGap, f.message.c_str());
    }
    doc.undoStack()->undo();
    QCOMPARE(savedBytes(doc, dir.filePath(QStringLiteral("after.grasp.json"))), before);
}

void AnalysisViewsTest::impossibleEditsSayWhy()
{
    GraspDocument doc;
    loadPaperExample(doc);
    QString why;
    QVERIFY(SnapContactCommand::create(&doc, GraspRef::fingerRef(0), &why) == nullptr);
    QVERIFY(why.contains(QStringLiteral("contact")));
    // Every contact pushing the object the same way: nothing balances it.
    Grasp g = doc.grasp();
    g.fingers.resize(1);
    doc.reset(g);
    why.clear();
    QVERIFY(BalanceForcesCommand::create(&doc, 0.1, &why) == nullptr);
    QVERIFY2(why.startsWith(QStringLiteral("No balanced forces")), qPrintable(why));
    QCOMPARE(doc.undoStack()->count(), 0);
}

void AnalysisViewsTest::penetrationIsDrawnRedAndClickingTheFindingSelectsItsParts()
{
    GraspDocument doc;
    loadPaperExample(doc);
    LayoutChecker checker(&doc);
    checker.checkNow();
    QVERIFY2(checker.errorCount() == 0, "the paper example has a clean layout");
    GraspCanvas canvas(&doc);
    canvas.resize(800, 600);
    canvas.fitToView();
    canvas.addOverlay(std::make_unique<LayoutOverlay>(&doc, &checker));
    const QImage clean = canvas.grab().toImage();
    // Push the object down into the fingers.
    Pose2 pose = doc.grasp().objectPose;
    pose.y -= 0.006;
    doc.setObjectPose(pose);
    checker.checkNow();
    QVERIFY(checker.errorCount() > 0);
    const QImage bad = canvas.grab().toImage();
    const int redBefore = countPixels(clean, clean.rect(), isRed);
    const int redAfter = countPixels(bad, bad.rect(), isRed);
    QVERIFY2(redAfter > redBefore + 300, qPrintable(QStringLiteral("%1 -> %2").arg(redBefore).arg(redAfter)));
    bad.save(QDir::temp().filePath(QStringLiteral("prehensile-checks-test.png")));

    ChecksPanel panel(&doc, &checker);
    QCOMPARE(panel.rowCount(), static_cast<int>(checker.findings().size()));
    const LayoutFinding& first = checker.findings().front();
    panel.activateFinding(0);
    QCOMPARE(checker.focusedFinding(), 0);
    const GraspRef sel = doc.selection();
    bool selectsAPart = false;
    for (const LayoutPart& part : first.parts) {
        selectsAPart |= (part.kind == LayoutPart::Kind::Link && sel == GraspRef::jointRef(part.finger, part.joint)) ||
                        (part.kind == LayoutPart::Kind::Contact &&
                         sel == GraspRef::contactRef(part.finger, part.joint, part.contact)) ||
                        (part.kind == LayoutPart::Kind::Object && sel == GraspRef::object()) ||
                        (part.kind == LayoutPart::Kind::Palm && sel == GraspRef::fingerRef(part.finger));
    }
    QVERIFY(selectsAPart);
}

void AnalysisViewsTest::closeHandIsOneUndoStepAndUndoRestoresTheFile()
{
    // Both joints of the right finger opened by 20 degrees: Close Hand turns them back to 45 and
    // 90 degrees (1e-9 rad) as one undo step; undo gives the opened grasp back byte for byte.
    QTemporaryDir dir;
    GraspDocument doc;
    loadPaperExample(doc);
    for (int j = 0; j < 2; ++j) {
        Joint opened = doc.grasp().fingers[0].joints[static_cast<std::size_t>(j)];
        opened.initialValue -= 20.0 * std::numbers::pi / 180.0;
        doc.undoStack()->push(
            editJointCommand(&doc, 0, j, doc.grasp().fingers[0].joints[static_cast<std::size_t>(j)], opened).release());
    }
    const QByteArray before = savedBytes(doc, dir.filePath(QStringLiteral("before.grasp.json")));
    const int count = doc.undoStack()->count();
    QString why;
    auto command = CloseHandCommand::create(&doc, 0.0, &why);
    QVERIFY2(command != nullptr, qPrintable(why));
    doc.undoStack()->push(command.release());
    QCOMPARE(doc.undoStack()->count(), count + 1);
    QVERIFY(std::abs(doc.grasp().fingers[0].joints[0].initialValue - std::numbers::pi / 4.0) < 1e-9);
    QVERIFY(std::abs(doc.grasp().fingers[0].joints[1].initialValue - std::numbers::pi / 2.0) < 1e-9);
    doc.recomputeNow();
    QCOMPARE(doc.analysis().verdict, Verdict::Stable);
    // Closed already: nothing to do, and it says so.
    QVERIFY(CloseHandCommand::create(&doc, 0.0, &why) == nullptr);
    QCOMPARE(why, QStringLiteral("The hand is closed already."));
    doc.undoStack()->undo();
    QCOMPARE(savedBytes(doc, dir.filePath(QStringLiteral("after.grasp.json"))), before);
}

void AnalysisViewsTest::keepingFingersClosedFollowsTheObjectInTheSameUndoStep()
{
    // With the toggle on, moving the object frame 0.5 mm re-places the fingers in the same
    // command: the layout stays clean, G^fs = 0; undo restores the file byte for byte, redo
    // the kept fingers exactly. With it off the same move leaves contacts off the outline.
    QTemporaryDir dir;
    GraspDocument doc;
    loadPaperExample(doc);
    LayoutChecker checker(&doc);
    const QByteArray before = savedBytes(doc, dir.filePath(QStringLiteral("before.grasp.json")));
    Pose2 moved = doc.grasp().objectPose;
    moved.x += 0.0005;
    doc.setKeepFingersClosed(true);
    doc.undoStack()->push(moveObjectCommand(&doc, doc.grasp().objectPose, moved).release());
    QCOMPARE(doc.undoStack()->count(), 1);
    checker.checkNow();
    QCOMPARE(checker.errorCount(), 0);
    doc.recomputeNow();
    QVERIFY(doc.analysis().wrench.norm() < 1e-9);
    const Grasp kept = doc.grasp();
    QVERIFY(kept.fingers[0].joints[0].initialValue != std::numbers::pi / 4.0);
    doc.undoStack()->undo();
    QCOMPARE(savedBytes(doc, dir.filePath(QStringLiteral("undone.grasp.json"))), before);
    doc.undoStack()->redo();
    QVERIFY(doc.grasp() == kept);
    doc.undoStack()->undo();
    doc.setKeepFingersClosed(false);
    doc.undoStack()->push(moveObjectCommand(&doc, doc.grasp().objectPose, moved).release());
    checker.checkNow();
    QVERIFY(checker.errorCount() > 0);
}

void AnalysisViewsTest::aGestureBackWhereItBeganLeavesNoUndoStep()
{
    // One gesture (one serial) out and back: the merged command is obsolete and the stack drops
    // it, with "Keep fingers on the object" on too, and the file is as it was, byte for byte.
    QTemporaryDir dir;
    GraspDocument doc;
    loadPaperExample(doc);
    const QByteArray before = savedBytes(doc, dir.filePath(QStringLiteral("before.grasp.json")));
    QVERIFY(!doc.isModified());
    for (const bool keep : {false, true}) {
        doc.setKeepFingersClosed(keep);
        const int serial = doc.nextGestureSerial();
        const Pose2 start = doc.grasp().objectPose;
        Pose2 moved = start;
        for (int step = 1; step <= 3; ++step) {
            moved.x = start.x + 0.0002 * step;
            doc.undoStack()->push(moveObjectCommand(&doc, start, moved, serial).release());
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(doc.isModified());
        doc.undoStack()->push(moveObjectCommand(&doc, start, start, serial).release());
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(!doc.isModified());
        QCOMPARE(savedBytes(doc, dir.filePath(QStringLiteral("back.grasp.json"))), before);
    }
    // A command whose value does not change is never pushed; one of another value or gesture is.
    const Joint j = doc.grasp().fingers[0].joints[0];
    doc.undoStack()->push(editJointCommand(&doc, 0, 0, j, j).release());
    QCOMPARE(doc.undoStack()->count(), 0);
    Joint stiffer = j;
    stiffer.stiffness *= 2.0;
    doc.undoStack()->push(editJointCommand(&doc, 0, 0, j, stiffer).release());
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.grasp().fingers[0].joints[0].stiffness, 2.0 * j.stiffness);
}

void AnalysisViewsTest::theChecksListFollowsEveryChangeAndEachRowSelectsThePartItNames()
{
    // Through a series of edits and their undos, with the event loop running as in the editor:
    // one row per finding, the header's counts those of the rows, no two rows alike, and a click
    // on a row selects the part its message names first (of the most specific kind).
    GraspDocument doc;
    loadPaperExample(doc);
    LayoutChecker checker(&doc);
    ChecksPanel panel(&doc, &checker);
    panel.show(); // a hidden list rebuilds when shown
    auto* summary = panel.findChild<QLabel*>(QStringLiteral("checksSummary"));
    auto* list = panel.findChild<QTreeWidget*>(QStringLiteral("checksList"));
    QVERIFY(summary != nullptr && list != nullptr);
    auto verify = [&](const char* state) {
        // The check runs on the next event-loop pass, and the list follows within its interval.
        QTest::qWait(ChecksPanel::coalesceMs + 30);
        const std::vector<LayoutFinding> findings = checker.findings();
        QVERIFY2(panel.rowCount() == static_cast<int>(findings.size()), state);
        int errors = 0;
        int warnings = 0;
        QSet<QString> rows;
        for (int i = 0; i < panel.rowCount(); ++i) {
            const QTreeWidgetItem* item = list->topLevelItem(i);
            QCOMPARE(item->text(1), QString::fromStdString(findings[static_cast<std::size_t>(i)].message));
            rows.insert(item->text(0) + QLatin1Char('|') + item->text(1));
            errors += findings[static_cast<std::size_t>(i)].severity == FindingSeverity::Error ? 1 : 0;
            warnings += findings[static_cast<std::size_t>(i)].severity == FindingSeverity::Warning ? 1 : 0;
        }
        QVERIFY2(rows.size() == panel.rowCount(), state);
        if (findings.empty()) {
            QVERIFY2(summary->text().contains(QStringLiteral("Layout clean")), state);
        } else {
            QVERIFY2(summary->text().contains(
                         QStringLiteral("<b>%1</b> error(s), <b>%2</b> warning(s)").arg(errors).arg(warnings)),
                     qPrintable(QString::fromLatin1(state) + QStringLiteral(": ") + summary->text()));
        }
        for (int i = 0; i < panel.rowCount(); ++i) {
            const LayoutFinding& f = findings[static_cast<std::size_t>(i)];
            panel.activateFinding(i);
            const GraspRef sel = doc.selection();
            const QString message = QString::fromStdString(f.message);
            QString selected;
            QStringList sameKind;
            for (const LayoutPart& part : f.parts) {
                const bool isSelected =
                    (part.kind == LayoutPart::Kind::Link && sel == GraspRef::jointRef(part.finger, part.joint)) ||
                    (part.kind == LayoutPart::Kind::Contact &&
                     sel == GraspRef::contactRef(part.finger, part.joint, part.contact)) ||
                    (part.kind == LayoutPart::Kind::Palm && sel == GraspRef::fingerRef(part.finger)) ||
                    (part.kind == LayoutPart::Kind::Object && sel == GraspRef::object());
                if (isSelected && selected.isEmpty()) {
                    selected = QString::fromStdString(partPath(part));
                    for (const LayoutPart& other : f.parts) {
                        if (other.kind == part.kind) {
                            sameKind << QString::fromStdString(partPath(other));
                        }
                    }
                }
            }
            QVERIFY2(!selected.isEmpty(), qPrintable(message));
            QVERIFY2(message.contains(selected), qPrintable(selected + QStringLiteral(" not in ") + message));
            for (const QString& other : sameKind) {
                QVERIFY2(!message.contains(other) || message.indexOf(selected) <= message.indexOf(other),
                         qPrintable(selected + QStringLiteral(" selected, ") + other +
                                    QStringLiteral(" named first: ") + message));
            }
        }
    };
    verify("paper example");
    QCOMPARE(panel.rowCount(), 0);
    Pose2 up = doc.grasp().objectPose;
    up.y += 0.005;
    doc.undoStack()->push(moveObjectCommand(&doc, doc.grasp().objectPose, up).release());
    verify("object 5 mm up");
    QVERIFY(panel.rowCount() >= 10);
    // The left finger's base moved onto the right one's: its links overlap the right finger's.
    const Pose2 right = doc.grasp().fingers[0].base;
    Pose2 left = doc.grasp().fingers[1].base;
    left.x = right.x - 0.004;
    doc.undoStack()->push(moveFingerCommand(&doc, 1, doc.grasp().fingers[1].base, left).release());
    verify("left finger onto the right one");
    const auto& findings = checker.findings();
    QVERIFY(std::any_of(findings.begin(), findings.end(),
                        [](const LayoutFinding& f) { return f.kind == FindingKind::LinkLinkOverlap; }));
    doc.undoStack()->undo();
    verify("finger move undone");
    doc.undoStack()->undo();
    verify("object move undone");
    QCOMPARE(panel.rowCount(), 0);
}

void AnalysisViewsTest::theBadgeSaysTheLayoutIsInvalidBeforeTheVerdict()
{
    GraspDocument doc;
    loadPaperExample(doc);
    LayoutChecker checker(&doc);
    auto canvas = shownCanvas(&doc);
    QVERIFY(canvas != nullptr);
    canvas->setLayoutChecker(&checker);
    QCOMPARE(canvas->badgeText(), QStringLiteral("STABLE"));
    Pose2 moved = doc.grasp().objectPose;
    moved.y += 0.005;
    doc.undoStack()->push(moveObjectCommand(&doc, doc.grasp().objectPose, moved).release());
    doc.recomputeNow();
    checker.checkNow();
    QCOMPARE(doc.analysis().verdict, Verdict::Stable); // the numbers alone still say stable
    QCOMPARE(canvas->badgeText(), QStringLiteral("LAYOUT INVALID: 10 ERRORS"));
}

void AnalysisViewsTest::plotsTakeTheDarkTheme()
{
    // The plot area was left white in the dark theme: under a dark palette the background, the
    // tick labels and the title take dark-theme colours, and back to light with a light one.
    GraspDocument doc;
    loadPaperExample(doc);
    PlotsPanel panel(&doc);
    QPalette dark = panel.palette();
    dark.setColor(QPalette::Base, QColor(0x22, 0x25, 0x2b));
    dark.setColor(QPalette::Window, QColor(0x2b, 0x2f, 0x36));
    panel.setPalette(dark);
    for (QCustomPlot* plot :
         {panel.eigenvalues()->plot(), panel.sweep()->plot(), panel.modeEnergy()->plot(), panel.margin()->plot()}) {
        QCOMPARE(QColor(grabPlot(plot).pixel(3, 3)), QColor(0x22, 0x25, 0x2b)); // the background
        QVERIFY(plot->xAxis->tickLabelColor().lightness() > 160);
    }
    QPalette light = dark;
    light.setColor(QPalette::Base, Qt::white);
    panel.setPalette(light);
    QCOMPARE(QColor(grabPlot(panel.eigenvalues()->plot()).pixel(3, 3)), QColor(Qt::white));
    QVERIFY(panel.eigenvalues()->plot()->xAxis->tickLabelColor().lightness() < 100);
}

void AnalysisViewsTest::theLoadMarginTabDrawsThePolarCurveOfLoadMargin()
{
    GraspDocument doc;
    loadPaperExample(doc);
    PlotsPanel panel(&doc);
    panel.resize(600, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.tabs()->setCurrentWidget(panel.margin());
    QCOMPARE(panel.currentPlot(), panel.margin()->plot());
    QTRY_COMPARE(panel.margin()->pointCount(), 361); // 360 directions, closed
    const LoadMargin m = loadMargin(doc.grasp(), doc.analysis(), 360);
    QVERIFY(m.ok);
    // The curve's points are the margins along their directions.
    auto* curve = qobject_cast<QCPCurve*>(panel.margin()->plot()->plottable(0));
    QVERIFY(curve != nullptr);
    for (int k : {0, 90, 200, 359}) {
        const QCPCurveData& p = *(curve->data()->at(k));
        const MarginDirection& d = m.forces[static_cast<std::size_t>(k)];
        QVERIFY(std::abs(p.key - d.margin * std::cos(d.angle)) < 1e-12);
        QVERIFY(std::abs(p.value - d.margin * std::sin(d.angle)) < 1e-12);
    }
    QVERIFY2(panel.margin()->titleText().contains(QStringLiteral("linear %1 N").arg(m.weakest.margin, 0, 'g', 3)),
             qPrintable(panel.margin()->titleText()));
    // Out of equilibrium there is no margin, and the title says why.
    Grasp g = doc.grasp();
    g.fingers[0].joints[0].link.contacts[0].normalForce = 3.0;
    doc.reset(g);
    doc.recomputeNow();
    QTRY_COMPARE(panel.margin()->pointCount(), 0);
    QVERIFY(panel.margin()->titleText().contains(QStringLiteral("not in equilibrium")));
    QString file =
        QDir::temp().filePath(QStringLiteral("prehensile-margin-%1.png").arg(QCoreApplication::applicationPid()));
    QString error;
    QVERIFY2(panel.exportCurrent(file, &error), qPrintable(error));
    QVERIFY(QFileInfo(file).size() > 1000);
    QFile::remove(file);
}

QTEST_MAIN(AnalysisViewsTest)
#include "AnalysisViewsTest.moc"
