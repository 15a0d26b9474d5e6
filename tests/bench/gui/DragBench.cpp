// 500 drag moves on the five-finger, four-joint hand in the full main window, offscreen. One
// move is: the mouse event, the command it pushes (merged into the drag's undo step), the
// batched analysis, and the repaint of what changed (canvas, panels). Reports the median and
// the 95th percentile of one move.
//
//   QT_QPA_PLATFORM=offscreen build/tests/bench/gui/prehensile-gui-bench
#include "../../core/LimitGrasp.h"
#include "canvas/GraspCanvas.h"
#include "document/ExampleGrasps.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "geometry/Kinematics.h"
#include "io/ProjectFile.h"
#include "window/AnalysisViews.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMouseEvent>
#include <QUndoStack>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

using namespace prehensile;
using namespace prehensile::widgets;

namespace {

class PaintCounter : public QObject {
public:
    int paints = 0;
    bool eventFilter(QObject*, QEvent* e) override
    {
        if (e->type() == QEvent::Paint) {
            ++paints;
        }
        return false;
    }
};

void sendMouse(QWidget* w, QEvent::Type type, const QPointF& p, Qt::MouseButtons buttons)
{
    QMouseEvent e(type, p, w->mapToGlobal(p), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                  Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

/// One mouse move of a drag and everything it sets off (the command, the batched analysis and
/// checks, the repaint of what changed), timed; the time is the benchmark iteration's.
double timedMove(benchmark::State& state, GraspCanvas* canvas, const QPointF& p)
{
    const auto start = std::chrono::steady_clock::now();
    sendMouse(canvas, QEvent::MouseMove, p, Qt::LeftButton);
    QApplication::processEvents(); // batched analysis, panels, repaint of the dirty widgets
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(seconds);
    return seconds;
}

QString fiveFingerHand()
{
    return QStringLiteral(PREHENSILE_SOURCE_DIR "/projects/five-finger-hand.grasp.json");
}

/// Opens `path` in the window as a user does; when it does not load, the benchmark is skipped
/// with the loader's message. Never time another grasp in its place: the numbers would be about
/// something else.
bool openOrSkip(benchmark::State& state, MainWindow& window, const QString& path)
{
    window.files()->setInteractive(false);
    if (window.files()->openFile(path)) {
        return true;
    }
    state.SkipWithError((path + QStringLiteral(": ") + window.files()->lastError()).toStdString().c_str());
    return false;
}

/// The window at 1400 x 880, shown, its canvas fitted to the grasp.
GraspCanvas* showFitted(MainWindow& window)
{
    window.resize(1400, 880);
    window.show();
    QApplication::processEvents();
    GraspCanvas* canvas = window.canvas();
    canvas->fitToView();
    QApplication::processEvents();
    return canvas;
}

/// The median, 95th percentile and longest of the move times, and the paints per move.
void reportMoves(benchmark::State& state, std::vector<double> times, int paints)
{
    std::sort(times.begin(), times.end());
    const auto at = [&](double q) {
        return times[std::min(times.size() - 1, static_cast<std::size_t>(q * times.size()))];
    };
    state.counters["median_ms"] = at(0.5) * 1e3;
    state.counters["p95_ms"] = at(0.95) * 1e3;
    state.counters["max_ms"] = times.back() * 1e3;
    state.counters["paints_per_move"] = static_cast<double>(paints) / static_cast<double>(times.size());
}

void BM_DragMoveFiveFingerHand(benchmark::State& state)
{
    MainWindow window;
    if (!openOrSkip(state, window, fiveFingerHand())) {
        return;
    }
    GraspCanvas* canvas = showFitted(window);
    PaintCounter counter;
    canvas->installEventFilter(&counter);

    // Turn the proximal joint of the middle finger: grab its first link 40 % along.
    GraspDocument* doc = window.document();
    const int finger = static_cast<int>(doc->grasp().fingers.size()) / 2;
    const FingerFrames frames = fingerFrames(doc->grasp().fingers[finger]);
    const Eigen::Vector2d pivot = frames.joints[0].topRightCorner<2, 1>();
    const Eigen::Vector2d arm =
        0.4 * doc->grasp().fingers[finger].joints[0].link.length * frames.joints[0].block<2, 1>(0, 0);
    sendMouse(canvas, QEvent::MouseButtonPress, canvas->toPx(pivot + arm), Qt::LeftButton);

    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(state.max_iterations));
    int k = 0;
    for (auto _ : state) {
        const double angle = 0.3 * std::sin(2.0 * std::numbers::pi * (k + 1) / 125.0);
        const QPointF p = canvas->toPx(pivot + Eigen::Rotation2Dd(angle) * arm);
        times.push_back(timedMove(state, canvas, p));
        ++k;
    }
    const int steps = doc->undoStack()->count();
    sendMouse(canvas, QEvent::MouseButtonRelease, canvas->toPx(pivot + arm), Qt::NoButton);
    reportMoves(state, times, counter.paints);
    state.counters["undo_steps"] = steps; // the whole drag merged into one
}

/// Keep fingers on the object while the object frame is dragged round a 1 mm circle: the five-
/// finger hand (five fingers of three joints round an ellipse, 10 pads, closed), every move
/// re-places all of them (Newton on the tangency conditions), re-balances the forces, re-analyses
/// and repaints.
void BM_DragObjectKeepClosedFiveFingerHand(benchmark::State& state)
{
    MainWindow window;
    if (!openOrSkip(state, window, fiveFingerHand())) {
        return;
    }
    window.document()->setKeepFingersClosed(true);
    GraspCanvas* canvas = showFitted(window);
    PaintCounter counter;
    canvas->installEventFilter(&counter);
    GraspDocument* doc = window.document();
    const Eigen::Vector2d origin(doc->grasp().objectPose.x, doc->grasp().objectPose.y);
    const std::optional<QPointF> grab = canvas->grabPoint(GraspRef::object());
    if (!grab || canvas->pickAt(*grab, false).kind != RefKind::Object) {
        state.SkipWithError("the object frame cannot be grabbed on the canvas");
        return;
    }
    const QPointF offset = *grab - canvas->toPx(origin);
    sendMouse(canvas, QEvent::MouseButtonPress, *grab, Qt::LeftButton);
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(state.max_iterations));
    int k = 0;
    for (auto _ : state) {
        const double a = 2.0 * std::numbers::pi * (k + 1) / 125.0;
        const QPointF p = canvas->toPx(origin + 0.001 * Eigen::Vector2d(std::cos(a) - 1.0, std::sin(a))) + offset;
        times.push_back(timedMove(state, canvas, p));
        ++k;
    }
    const int steps = doc->undoStack()->count();
    const int errors = window.analysisViews()->checker()->errorCount();
    sendMouse(canvas, QEvent::MouseButtonRelease, *grab, Qt::NoButton);
    reportMoves(state, times, counter.paints);
    state.counters["undo_steps"] = steps;
    state.counters["layout_errors_at_end"] = errors; // 0: the fingers stayed on the object
}
BENCHMARK(BM_DragObjectKeepClosedFiveFingerHand)->Iterations(500)->UseManualTime()->Unit(benchmark::kMillisecond);

/// The grasp at every file limit (16 x 10 x 8 contacts, 256-vertex outline), written once.
QString limitGraspFile()
{
    static const QString path = [] {
        const QString p = QDir::temp().filePath(QStringLiteral("prehensile-bench-limits.grasp.json"));
        saveProjectFile(p.toStdString(), prehensile::test::limitGrasp());
        return p;
    }();
    return path;
}

/// Opening the limit grasp in the window as a user does: load, analysis, layout checks, every
/// panel and the first paint of the whole window. The acceptance budget is 2 s.
void BM_OpenGraspAtEveryLimit(benchmark::State& state)
{
    const QString path = limitGraspFile();
    for (auto _ : state) {
        MainWindow window;
        window.files()->setInteractive(false);
        window.resize(1680, 1050);
        window.show();
        QApplication::processEvents();
        const auto start = std::chrono::steady_clock::now();
        if (!window.files()->openFile(path)) {
            state.SkipWithError(window.files()->lastError().toStdString().c_str());
            return;
        }
        window.canvas()->fitToView();
        window.document()->recomputeNow();
        window.analysisViews()->checker()->checkNow();
        QApplication::processEvents();
        benchmark::DoNotOptimize(window.grab());
        const auto stop = std::chrono::steady_clock::now();
        state.SetIterationTime(std::chrono::duration<double>(stop - start).count());
    }
}

/// Drag moves on the limit grasp (on link 3 of the first finger: whatever part the press picks).
void BM_DragMoveGraspAtEveryLimit(benchmark::State& state)
{
    MainWindow window;
    if (!openOrSkip(state, window, limitGraspFile())) {
        return;
    }
    window.resize(1400, 880);
    window.show();
    QApplication::processEvents();
    GraspCanvas* canvas = window.canvas();
    canvas->fitToView();
    QApplication::processEvents();
    GraspDocument* doc = window.document();
    const std::optional<QPointF> grab = canvas->grabPoint(GraspRef::jointRef(0, 3), 0.5);
    if (!grab) {
        state.SkipWithError("the first link is not on the canvas");
        return;
    }
    sendMouse(canvas, QEvent::MouseButtonPress, *grab, Qt::LeftButton);
    std::vector<double> times;
    int k = 0;
    for (auto _ : state) {
        const QPointF p = *grab + QPointF(0.0, 8.0 * std::sin(2.0 * std::numbers::pi * (k + 1) / 25.0));
        times.push_back(timedMove(state, canvas, p));
        ++k;
    }
    sendMouse(canvas, QEvent::MouseButtonRelease, *grab, Qt::NoButton);
    std::sort(times.begin(), times.end());
    state.counters["median_ms"] = times[times.size() / 2] * 1e3;
    state.counters["p95_ms"] = times[std::min(times.size() - 1, times.size() * 95 / 100)] * 1e3;
    state.counters["undo_steps"] = doc->undoStack()->count();
}

} // namespace

BENCHMARK(BM_OpenGraspAtEveryLimit)->Iterations(3)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragMoveGraspAtEveryLimit)->Iterations(50)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragMoveFiveFingerHand)->Iterations(500)->UseManualTime()->Unit(benchmark::kMillisecond);

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("PrehensileBench"));
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
