// Mouse on the canvas -> commands -> model: the joint turns by the angle the mouse swept about
// the joint axis, the contact slides by the mouse's travel along the link, one drag is one undo
// step, Esc cancels, and the analysis panel shows exactly what analyze() gives afterwards.
#include "WidgetTestSupport.h"

#include "canvas/GridItem.h"
#include "commands/ValueCommands.h"
#include "document/ExampleGrasps.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "panels/AnalysisPanel.h"
#include "presentation/AnalysisFormat.h"
#include "quality/GraspQuality.h"

#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <numbers>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

class CanvasInteractionTest : public QObject {
    Q_OBJECT
private slots:
    void init();
    void theViewStaysFittedThroughResizesUntilTheUserZooms();
    void cleanup();
    void dragLinkTurnsRevoluteJointByTheSweptAngle();
    void dragContactSlidesItAlongTheLink();
    void dragLinkSlidesPrismaticJointByTheTravelAlongItsAxis();
    void shiftDragOfLinkEndChangesItsLength();
    void dragFingerBaseMovesTheFinger();
    void oneDragIsOneUndoStep();
    void escapeCancelsTheDrag();
    void arrowKeysNudgeTheSelection();
    void analysisPanelShowsExactlyWhatAnalyzeGives();
    void degenerateGraspShowsTheCoreErrorAndNoNumbers();
    void fingersKeptInALayerShowWhatAFreshCanvasShows();
    void forceArrowsAreDrawnOnARoundScale();
    void centreOfMassDragsInTheObjectFrameAsOneUndoStep();
    void theWeightIsDrawnAtTheCentreOfMass();

private:
    /// Presses at `from`, moves in `steps` to `to`, releases.
    void drag(const QPoint& from, const QPoint& to, int steps = 12, Qt::KeyboardModifiers mods = {});
    std::unique_ptr<GraspDocument> doc_;
    std::unique_ptr<GraspCanvas> canvas_;
};

void CanvasInteractionTest::init()
{
    doc_ = std::make_unique<GraspDocument>();
    doc_->reset(ExampleGrasps::paperExample());
    canvas_ = shownCanvas(doc_.get());
    QVERIFY(canvas_ != nullptr);
    doc_->recomputeNow();
}

void CanvasInteractionTest::cleanup()
{
    canvas_.reset();
    doc_.reset();
}

void CanvasInteractionTest::drag(const QPoint& from, const QPoint& to, int steps, Qt::KeyboardModifiers mods)
{
    mouseDrag(canvas_.get(), from, to, steps, mods);
}

void CanvasInteractionTest::dragLinkTurnsRevoluteJointByTheSweptAngle()
{
    const double q0 = doc_->grasp().fingers[0].joints[0].initialValue;
    const FingerFrames frames = fingerFrames(doc_->grasp().fingers[0]);
    const Eigen::Vector2d pivot = origin(frames.joints[0]);
    const Eigen::Vector2d axis = xAxis(frames.joints[0]);
    // Grab link 1 of the right finger 8 mm from its joint (away from the contact), turn it 20 degrees.
    const QPoint press = pixelOf(*canvas_, pivot + 0.008 * axis);
    const double turn = 20.0 * std::numbers::pi / 180.0;
    const Eigen::Vector2d target = pivot + Eigen::Rotation2Dd(turn) * (0.008 * axis);
    const QPoint release = pixelOf(*canvas_, target);
    drag(press, release);

    const double swept =
        std::atan2((modelAt(*canvas_, release) - pivot).y(), (modelAt(*canvas_, release) - pivot).x()) -
        std::atan2((modelAt(*canvas_, press) - pivot).y(), (modelAt(*canvas_, press) - pivot).x());
    const double q = doc_->grasp().fingers[0].joints[0].initialValue;
    QVERIFY2(std::abs(q - (q0 + swept)) < 1e-12, qPrintable(QString::number(q - q0 - swept)));
    QVERIFY(std::abs((q - q0) - turn) < 1.0 * std::numbers::pi / 180.0); // within a pixel's worth
    // The rest of the finger is untouched; the distal link followed through the kinematics.
    QCOMPARE(doc_->grasp().fingers[0].joints[1], ExampleGrasps::paperExample().fingers[0].joints[1]);
    QCOMPARE(doc_->selection(), GraspRef::jointRef(0, 0));
}

void CanvasInteractionTest::dragLinkSlidesPrismaticJointByTheTravelAlongItsAxis()
{
    const LoadResult gripper = loadProjectFile(PREHENSILE_SOURCE_DIR "/projects/parallel-gripper.grasp.json");
    QVERIFY(gripper.ok());
    doc_->reset(*gripper.grasp);
    canvas_->fitToView();
    QCOMPARE(doc_->grasp().fingers[1].joints[0].type, JointType::Prismatic);
    const double q0 = doc_->grasp().fingers[1].joints[0].initialValue;
    const std::optional<QPointF> grab = canvas_->grabPoint(GraspRef::jointRef(1, 0), 0.3);
    QVERIFY(grab.has_value());
    const QPoint press = grab->toPoint();
    QCOMPARE(canvas_->pickAt(QPointF(press), false), GraspRef::jointRef(1, 0));
    const Eigen::Vector2d axis = canvas_->fingerItems()[1].links()[0].axis;
    // 30 px along the slide and 12 px across it: only the part along the axis counts.
    const Eigen::Vector2d across(-axis.y(), axis.x());
    const double px = 1.0 / canvas_->view().scale;
    const QPoint release = pixelOf(*canvas_, modelAt(*canvas_, press) + 30.0 * px * axis + 12.0 * px * across);
    drag(press, release);
    const double travel = (modelAt(*canvas_, release) - modelAt(*canvas_, press)).dot(axis);
    const double q = doc_->grasp().fingers[1].joints[0].initialValue;
    QVERIFY2(std::abs(q - (q0 + travel)) < 1e-12, qPrintable(QString::number(q - q0 - travel)));
    QVERIFY(std::abs(travel - 30.0 * px) < 1.5 * px);
    QCOMPARE(doc_->undoStack()->count(), 1);
    QCOMPARE(doc_->undoStack()->text(0), QStringLiteral("Move joint"));
}

void CanvasInteractionTest::dragContactSlidesItAlongTheLink()
{
    const GraspRef ref = GraspRef::contactRef(0, 1, 0);
    const double p0 = doc_->contact(ref).position;
    const FingerFrames frames = fingerFrames(doc_->grasp().fingers[0]);
    const Eigen::Vector2d axis = xAxis(frames.joints[1]);
    const Eigen::Vector2d point = origin(frames.linkContacts[1][0]);
    const QPoint press = pixelOf(*canvas_, point);
    const QPoint release = pixelOf(*canvas_, point + 0.006 * axis + 0.002 * Eigen::Vector2d(-axis.y(), axis.x()));
    drag(press, release);

    const double expected = p0 + (modelAt(*canvas_, release) - modelAt(*canvas_, press)).dot(axis);
    const double p = doc_->contact(ref).position;
    QVERIFY2(std::abs(p - expected) < 1e-12, qPrintable(QString::number(p - expected)));
    QVERIFY(std::abs((p - p0) - 0.006) < 0.0003); // the sideways part of the motion is ignored
    QCOMPARE(doc_->selection(), ref);
}

void CanvasInteractionTest::shiftDragOfLinkEndChangesItsLength()
{
    const double l0 = doc_->grasp().fingers[1].joints[1].link.length;
    const FingerFrames frames = fingerFrames(doc_->grasp().fingers[1]);
    const Eigen::Vector2d axis = xAxis(frames.joints[1]);
    const Eigen::Vector2d end = origin(frames.joints[1]) + l0 * axis;
    const QPoint press = pixelOf(*canvas_, end);
    const QPoint release = pixelOf(*canvas_, end + 0.005 * axis);
    drag(press, release, 8, Qt::ShiftModifier);
    const double expected = l0 + (modelAt(*canvas_, release) - modelAt(*canvas_, press)).dot(axis);
    QVERIFY(std::abs(doc_->grasp().fingers[1].joints[1].link.length - expected) < 1e-12);
    QCOMPARE(doc_->grasp().fingers[1].joints[1].initialValue,
             ExampleGrasps::paperExample().fingers[1].joints[1].initialValue);
}

void CanvasInteractionTest::centreOfMassDragsInTheObjectFrameAsOneUndoStep()
{
    // Without a mass there is no centre of mass to grab.
    QVERIFY(!canvas_->grabPoint(GraspRef::centreOfMass()).has_value());
    Grasp g = ExampleGrasps::paperExample();
    g.objectPose.theta = 0.5; // the drag is in the base frame, the centre of mass in the object frame
    g.load.mass = 0.05;
    doc_->reset(g);
    doc_->recomputeNow();
    const std::optional<QPointF> grab = canvas_->grabPoint(GraspRef::centreOfMass());
    QVERIFY(grab.has_value());
    // On the object frame's origin the frame wins; Shift grabs the centre of mass.
    QCOMPARE(canvas_->pickAt(*grab, false), GraspRef::object());
    QCOMPARE(canvas_->pickAt(*grab, true), GraspRef::centreOfMass());
    const QPoint press = grab->toPoint();
    const QPoint release = press + QPoint(25, 30);
    drag(press, release, 10, Qt::ShiftModifier);
    const Eigen::Vector2d moved = modelAt(*canvas_, release) - modelAt(*canvas_, press);
    const Eigen::Vector2d expected = Eigen::Rotation2Dd(-0.5) * moved;
    QVERIFY2((doc_->grasp().load.centreOfMass - expected).norm() < 1e-12,
             qPrintable(QString::number((doc_->grasp().load.centreOfMass - expected).norm())));
    QCOMPARE(doc_->grasp().objectPose, g.objectPose);
    QCOMPARE(doc_->undoStack()->count(), 1);
    QCOMPARE(doc_->undoStack()->text(0), QStringLiteral("Move centre of mass"));
    // Off the frame's origin, a plain press grabs it; the analysis has the moved weight's moment.
    doc_->recomputeNow();
    const Eigen::Vector2d c = doc_->grasp().load.centreOfMass;
    const Eigen::Vector2d gravity = Eigen::Rotation2Dd(-0.5) * g.load.gravity;
    QVERIFY(std::abs(doc_->analysis().loadWrench.z() - 0.05 * (c.x() * gravity.y() - c.y() * gravity.x())) < 1e-15);
    QCOMPARE(canvas_->pickAt(*canvas_->grabPoint(GraspRef::centreOfMass()), false), GraspRef::centreOfMass());
    doc_->undoStack()->undo();
    QCOMPARE(doc_->grasp().load, g.load);
}

void CanvasInteractionTest::theWeightIsDrawnAtTheCentreOfMass()
{
    Grasp g = ExampleGrasps::paperExample();
    g.load.centreOfMass = {0.0, -0.004};
    doc_->reset(g);
    doc_->recomputeNow();
    canvas_->repaint();
    const QImage before = canvas_->grab().toImage();
    g.load.mass = 0.2; // 1.96 N, drawn on the force arrows' scale below the centre of mass
    doc_->reset(g);
    doc_->recomputeNow();
    canvas_->repaint();
    const QImage after = canvas_->grab().toImage();
    const QPointF com = *canvas_->grabPoint(GraspRef::centreOfMass());
    // Pixels change along the arrow under the centre of mass, none far above it.
    const auto changedIn = [&](const QRect& box) {
        int changed = 0;
        for (int y = box.top(); y <= box.bottom(); ++y) {
            for (int x = box.left(); x <= box.right(); ++x) {
                if (QRect(QPoint(), after.size()).contains(x, y) && before.pixel(x, y) != after.pixel(x, y)) {
                    ++changed;
                }
            }
        }
        return changed;
    };
    const QPoint c = com.toPoint();
    QVERIFY(changedIn(QRect(c.x() - 3, c.y() + 12, 7, 10)) > 10);
    QCOMPARE(changedIn(QRect(c.x() - 3, c.y() - 60, 7, 10)), 0);
}

void CanvasInteractionTest::dragFingerBaseMovesTheFinger()
{
    const Pose2 b0 = doc_->grasp().fingers[1].base;
    const QPoint press = pixelOf(*canvas_, {b0.x, b0.y});
    const QPoint release = press + QPoint(-30, 12);
    drag(press, release);
    const Eigen::Vector2d d = modelAt(*canvas_, release) - modelAt(*canvas_, press);
    const Pose2 b = doc_->grasp().fingers[1].base;
    QVERIFY(std::abs(b.x - (b0.x + d.x())) < 1e-12);
    QVERIFY(std::abs(b.y - (b0.y + d.y())) < 1e-12);
    QCOMPARE(b.theta, b0.theta);
}

void CanvasInteractionTest::oneDragIsOneUndoStep()
{
    const Grasp original = doc_->grasp();
    const FingerFrames frames = fingerFrames(original.fingers[0]);
    const Eigen::Vector2d pivot = origin(frames.joints[0]);
    const QPoint press = pixelOf(*canvas_, pivot + 0.008 * xAxis(frames.joints[0]));
    drag(press, press + QPoint(-40, 25), 40);
    QCOMPARE(doc_->undoStack()->count(), 1);
    drag(pixelOf(*canvas_, {original.objectPose.x, original.objectPose.y}),
         pixelOf(*canvas_, {original.objectPose.x, original.objectPose.y}) + QPoint(15, 9), 25);
    QCOMPARE(doc_->undoStack()->count(), 2);
    QVERIFY(!(doc_->grasp() == original));
    doc_->undoStack()->undo();
    doc_->undoStack()->undo();
    QVERIFY(doc_->grasp() == original);
    doc_->undoStack()->redo();
    QVERIFY(doc_->grasp().fingers[0].joints[0].initialValue != original.fingers[0].joints[0].initialValue);
    // A click without motion selects and leaves no undo step.
    doc_->undoStack()->clear();
    QTest::mouseClick(canvas_.get(), Qt::LeftButton, {}, pixelOf(*canvas_, {original.fingers[0].base.x, 0.0}));
    QCOMPARE(doc_->undoStack()->count(), 0);
    QCOMPARE(doc_->selection(), GraspRef::fingerRef(0));
}

void CanvasInteractionTest::escapeCancelsTheDrag()
{
    const Grasp original = doc_->grasp();
    const FingerFrames frames = fingerFrames(original.fingers[0]);
    const QPoint press = pixelOf(*canvas_, origin(frames.linkContacts[0][0]));
    QTest::mousePress(canvas_.get(), Qt::LeftButton, {}, press);
    for (int k = 1; k <= 10; ++k) {
        QTest::mouseMove(canvas_.get(), press + QPoint(3 * k, 2 * k));
    }
    QVERIFY(!(doc_->grasp() == original)); // live while the mouse moves
    QTest::keyClick(canvas_.get(), Qt::Key_Escape);
    QVERIFY(doc_->grasp() == original);
    QCOMPARE(doc_->undoStack()->count(), 0);
    QVERIFY(!doc_->undoStack()->canRedo());
    QTest::mouseRelease(canvas_.get(), Qt::LeftButton, {}, press + QPoint(30, 20));
    QVERIFY(doc_->grasp() == original);
    QVERIFY(!canvas_->dragging());
}

void CanvasInteractionTest::arrowKeysNudgeTheSelection()
{
    const Grasp original = doc_->grasp();
    doc_->setSelection(GraspRef::jointRef(1, 0));
    QTest::keyClick(canvas_.get(), Qt::Key_Right);
    QTest::keyClick(canvas_.get(), Qt::Key_Right, Qt::ShiftModifier);
    const double q = doc_->grasp().fingers[1].joints[0].initialValue;
    QVERIFY(std::abs(q - (original.fingers[1].joints[0].initialValue + 5.5 * std::numbers::pi / 180.0)) < 1e-12);
    doc_->setSelection(GraspRef::object());
    QTest::keyClick(canvas_.get(), Qt::Key_Up);
    QVERIFY(std::abs(doc_->grasp().objectPose.y - (original.objectPose.y + 0.0001)) < 1e-15);
    while (doc_->undoStack()->canUndo()) {
        doc_->undoStack()->undo();
    }
    QVERIFY(doc_->grasp() == original);
}

void CanvasInteractionTest::analysisPanelShowsExactlyWhatAnalyzeGives()
{
    AnalysisPanel panel(doc_.get());
    const FingerFrames frames = fingerFrames(doc_->grasp().fingers[0]);
    const Eigen::Vector2d pivot = origin(frames.joints[0]);
    drag(pixelOf(*canvas_, pivot + 0.008 * xAxis(frames.joints[0])),
         pixelOf(*canvas_, pivot + Eigen::Vector2d(0.002, 0.008)));
    const Eigen::Vector2d c = origin(frames.linkContacts[1][0]);
    drag(pixelOf(*canvas_, c), pixelOf(*canvas_, c + 0.004 * xAxis(frames.joints[1])));
    QTRY_VERIFY(!doc_->analysisStale()); // the batched recompute ran on the event loop

    const Analysis expected = analyze(doc_->grasp());
    QVERIFY(expected.valid());
    const AnalysisPanel::Scales scales = AnalysisPanel::scalesOf(expected, doc_->grasp());
    // Each cell is the value analyze() gives, as text: the same six digits, and it reads back to
    // the value within that precision (round-off below 1e-12 of the quantity's size reads 0).
    auto check = [](QTableWidgetItem* item, double value, double scale) {
        QVERIFY(item != nullptr);
        QCOMPARE(item->text(), AnalysisFormat::number(value, scale));
        QVERIFY2(std::abs(item->text().toDouble() - value) <= 5e-6 * std::abs(value) + 1e-12 * scale,
                 qPrintable(item->text() + " vs " + QString::number(value, 'g', 17)));
    };
    QCOMPARE(panel.bannerText(), AnalysisFormat::verdictTitle(expected.verdict).toUpper());
    for (int c2 = 0; c2 < 3; ++c2) {
        check(panel.wrenchTable()->item(0, c2), expected.wrench(c2), scales.force);
        for (int r = 0; r < 3; ++r) {
            check(panel.stiffnessTable()->item(r, c2), expected.stiffness(r, c2), scales.stiffness);
        }
    }
    for (int p = 0; p < 3; ++p) {
        check(panel.eigenTable()->item(p, 0), expected.eigenvalues(p), scales.stiffness);
        QCOMPARE(panel.eigenTable()->item(p, 1)->text(), AnalysisFormat::eigenvalueUnit(expected.eigenvectors.col(p)));
        for (int k = 0; k < 3; ++k) {
            // A unit vector's components to four decimals; every digit in the tooltip.
            QTableWidgetItem* item = panel.eigenTable()->item(p, 2 + k);
            QCOMPARE(item->text(), AnalysisFormat::unitComponent(expected.eigenvectors(k, p)));
            QVERIFY(std::abs(item->text().toDouble() - expected.eigenvectors(k, p)) <= 5e-5);
            QCOMPARE(item->toolTip().toDouble(), expected.eigenvectors(k, p));
        }
    }
    QCOMPARE(panel.torqueTable()->rowCount(), static_cast<int>(expected.fingers.size()));
    for (int i = 0; i < static_cast<int>(expected.fingers.size()); ++i) {
        for (int j = 0; j < expected.fingers[i].jointTorques.size(); ++j) {
            check(panel.torqueTable()->item(i, j), expected.fingers[i].jointTorques(j), scales.torque);
        }
    }
    // The edit changed the numbers: they are not the paper example's any more.
    QVERIFY(std::abs(expected.stiffness(0, 0) - 620.704239) > 1e-3);

    // Force closure and epsilon, to three digits, as graspQuality gives them for the edited grasp;
    // then a grasp that is not closed says why.
    const GraspQuality quality = graspQuality(doc_->grasp());
    QVERIFY(quality.forceClosure);
    QVERIFY2(panel.qualityText().contains(QString::number(quality.epsilonL1, 'g', 3)), qPrintable(panel.qualityText()));
    QVERIFY(panel.qualityText().startsWith(QStringLiteral("Force closure: yes")));
    Grasp one = doc_->grasp();
    one.fingers.pop_back(); // one finger: its two contacts cannot hold the object
    doc_->reset(one);
    doc_->recomputeNow();
    QVERIFY2(panel.qualityText().startsWith(QStringLiteral("Force closure: no: ")), qPrintable(panel.qualityText()));
    QVERIFY(panel.qualityText().contains(QString::fromStdString(graspQuality(one).error)));
}

void CanvasInteractionTest::degenerateGraspShowsTheCoreErrorAndNoNumbers()
{
    AnalysisPanel panel(doc_.get());
    Grasp g = doc_->grasp();
    for (Finger& f : g.fingers) {
        for (Joint& j : f.joints) {
            j.link.contacts.clear();
        }
    }
    doc_->reset(g);
    QTRY_VERIFY(!doc_->analysisStale());
    const Analysis expected = analyze(g);
    QVERIFY(!expected.valid());
    QVERIFY(!expected.problems.empty());
    QVERIFY(panel.problemsText().contains(QString::fromStdString(expected.problems.front().message)));
    QCOMPARE(panel.bannerText(), AnalysisFormat::verdictTitle(Verdict::Degenerate).toUpper());
    QVERIFY(panel.stiffnessTable()->item(0, 0) == nullptr || panel.stiffnessTable()->item(0, 0)->text().isEmpty());
    QVERIFY(!panel.stiffnessTable()->isVisibleTo(&panel));
}

void CanvasInteractionTest::theViewStaysFittedThroughResizesUntilTheUserZooms()
{
    // The first view was left at the scale of the canvas's first size: now every resize refits
    // until the user zooms or pans; F (fitToView) fits again.
    GraspDocument doc;
    doc.reset(ExampleGrasps::paperExample());
    auto canvas = shownCanvas(&doc);
    QVERIFY(canvas != nullptr);
    const double small = canvas->view().scale;
    canvas->resize(1800, 1400);
    QVERIFY(canvas->view().scale > 1.5 * small);
    const QPointF centre = canvas->toPx(Eigen::Vector2d(0.0, doc.grasp().objectPose.y));
    QVERIFY(std::abs(centre.x() - 900.0) < 120.0);
    const double fitted = canvas->view().scale;
    canvas->zoomIn();
    const double zoomed = canvas->view().scale;
    canvas->resize(900, 700);
    QCOMPARE(canvas->view().scale, zoomed); // the user's zoom is kept
    canvas->fitToView();
    canvas->resize(1800, 1400);
    QCOMPARE(canvas->view().scale, fitted);
}

namespace {

/// Pixels that differ between two images of one size.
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

} // namespace

// A change that moves one finger repaints that finger over a layer holding the others: after each
// kind of change (one finger turned again and again, then another, a selection, an undo) the
// canvas shows exactly what a canvas that never kept a layer shows for the same grasp and view.
void CanvasInteractionTest::fingersKeptInALayerShowWhatAFreshCanvasShows()
{
    const LoadResult hand = loadProjectFile(PREHENSILE_SOURCE_DIR "/projects/five-finger-hand.grasp.json");
    QVERIFY2(hand.ok(), hand.error.message.c_str());
    doc_->reset(*hand.grasp);
    canvas_->fitToView();
    QTest::mouseMove(canvas_.get(), QPoint(2, 2)); // nothing hovered
    doc_->recomputeNow();
    const auto matchesAFreshCanvas = [&](const char* after) {
        QCoreApplication::processEvents();
        GraspDocument fresh;
        fresh.reset(doc_->grasp());
        fresh.setSelection(doc_->selection());
        fresh.recomputeNow();
        std::unique_ptr<GraspCanvas> other = shownCanvas(&fresh);
        QVERIFY(other != nullptr);
        other->setView(canvas_->view());
        QCoreApplication::processEvents();
        const QImage kept = canvas_->grab().toImage();
        const QImage drawn = other->grab().toImage();
        QCOMPARE(kept.size(), drawn.size());
        const int differ = differingPixels(kept, drawn);
        QVERIFY2(differ == 0, qPrintable(QStringLiteral("after %1: %2 pixels differ").arg(after).arg(differ)));
    };
    matchesAFreshCanvas("opening");
    // The middle finger's first joint, turned in ten steps: the layer is kept through them.
    const int middle = 2;
    const double q0 = doc_->grasp().fingers[middle].joints[0].initialValue;
    for (int k = 1; k <= 10; ++k) {
        const double before = doc_->grasp().fingers[middle].joints[0].initialValue;
        doc_->undoStack()->push(moveJointCommand(doc_.get(), middle, 0, before, q0 + 0.01 * k).release());
        QCoreApplication::processEvents();
    }
    matchesAFreshCanvas("turning the middle finger");
    const double q1 = doc_->grasp().fingers[0].joints[1].initialValue;
    doc_->undoStack()->push(moveJointCommand(doc_.get(), 0, 1, q1, q1 - 0.05).release());
    matchesAFreshCanvas("turning the first finger");
    doc_->setSelection(GraspRef::jointRef(3, 1));
    matchesAFreshCanvas("selecting a link of a finger in the layer");
    while (doc_->undoStack()->canUndo()) {
        doc_->undoStack()->undo();
    }
    matchesAFreshCanvas("undoing everything");
}

// The force-arrow scale is the largest 1, 2 or 5 x 10^k m/N that keeps the largest force within
// 25 % of the hand's size: a drag that changes the hand's size a little leaves it, and so every
// arrow and every finger not dragged, as it was.
void CanvasInteractionTest::forceArrowsAreDrawnOnARoundScale()
{
    const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-15 * std::abs(b); };
    QVERIFY(near(GridItem::niceAtMost(0.0195), 0.01));
    QVERIFY(near(GridItem::niceAtMost(0.02), 0.02));
    QVERIFY(near(GridItem::niceAtMost(0.049), 0.02));
    QVERIFY(near(GridItem::niceAtMost(0.051), 0.05));
    QVERIFY(near(GridItem::niceAtMost(7.0), 5.0));
    QVERIFY(near(GridItem::niceAtMost(1e300), 1e300));
    QVERIFY(GridItem::niceAtMost(1e-310) > 0.0 && GridItem::niceAtMost(1e-310) <= 1e-310);
    QVERIFY(near(GridItem::niceAtLeast(0.0195), 0.02));
    QVERIFY(near(GridItem::niceAtLeast(3.0), 5.0));
    QVERIFY(near(GridItem::niceAtLeast(6.0), 10.0));
    QVERIFY(near(GridItem::niceAtLeast(10.0), 10.0));

    // Turning a joint a little leaves the scale, and so the arrows of the other finger, unchanged.
    QImage before = canvas_->grab().toImage();
    const double q = doc_->grasp().fingers[0].joints[1].initialValue;
    doc_->undoStack()->push(moveJointCommand(doc_.get(), 0, 1, q, q + 0.02).release());
    QCoreApplication::processEvents();
    QImage after = canvas_->grab().toImage();
    // The other finger (finger 1) and its contacts are drawn where they were: compare the half of
    // the canvas it is on (the paper example's fingers are left and right of the object).
    const double fingerX = canvas_->toPx(canvas_->fingerItems()[1].basePoint()).x();
    const double otherX = canvas_->toPx(canvas_->fingerItems()[0].basePoint()).x();
    QVERIFY(std::abs(fingerX - otherX) > 100.0);
    const QRect half = fingerX < otherX
                           ? QRect(0, 0, static_cast<int>((fingerX + otherX) / 2) - 40, before.height())
                           : QRect(static_cast<int>((fingerX + otherX) / 2) + 40, 0, before.width(), before.height());
    QCOMPARE(after.copy(half), before.copy(half));
}

QTEST_MAIN(CanvasInteractionTest)
#include "CanvasInteractionTest.moc"
