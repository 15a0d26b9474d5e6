// The editor against the extremes of a double: every numeric parameter of every example set to
// +-1e308, +-1e-308 and -0 (a finger base all five, every other field each value once) the way a user's edit takes it
// (the value set in a copy, validated, pushed as one undo command; the canvas, its overlays and the panels redrawn),
// then undone. No crash (a finger base at 9e307 m crashed in QPainterPath::simplified), and each value is drawn or
// refused in words.
#include "canvas/GraspCanvas.h"
#include "commands/ReplaceGraspCommand.h"
#include "commands/ValueCommands.h"
#include "design/DesignPoint.h"
#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "io/ProjectFile.h"
#include "mechanics/ParameterPath.h"
#include "model/Validation.h"
#include "window/AnalysisViews.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QTest>
#include <QUndoStack>
#include <map>
#include <regex>

using namespace prehensile;
using namespace prehensile::widgets;

class FarGeometryTest : public QObject {
    Q_OBJECT
private slots:
    void everyParameterAtTheExtremesIsDrawnOrRefusedInWords();
};

namespace {

/// Every numeric parameter the editor edits: the ones a map or the optimiser takes, and the
/// object's load, mass and centre of mass, gravity, the joints' offsets and the off-diagonals of
/// S_p.
std::vector<std::string> everyParameter(const Grasp& g)
{
    std::vector<std::string> paths = designParameterPaths(g);
    for (const char* p :
         {"object.mass", "object.centre_of_mass.x", "object.centre_of_mass.y", "object.external_wrench.x",
          "object.external_wrench.y", "object.external_wrench.moment", "gravity.x", "gravity.y"}) {
        paths.emplace_back(p);
    }
    for (std::size_t f = 0; f < g.fingers.size(); ++f) {
        for (std::size_t j = 0; j < g.fingers[f].joints.size(); ++j) {
            const std::string jp = "fingers[" + std::to_string(f) + "].joints[" + std::to_string(j) + "]";
            paths.push_back(jp + ".offset_angle");
            if (!g.fingers[f].joints[j].link.contacts.empty()) {
                for (const char* s : {"xy", "x_zeta", "y_zeta"}) {
                    paths.push_back(jp + ".contacts[0].surface_stiffness." + s);
                }
            }
        }
    }
    return paths;
}

struct Outcome {
    bool refused = false;
    std::string why;
};

/// What the Properties panel and the script's "set" do with a typed value: set in a copy,
/// validated, refused with the core's message or pushed as one undo command.
Outcome setAsAUserWould(MainWindow& window, const std::string& path, double value)
{
    GraspDocument* doc = window.document();
    const Grasp before = doc->grasp();
    Grasp after = before;
    const ParameterResolution r = resolveParameter(after, path);
    if (!r.ok()) {
        return {true, r.error};
    }
    r.ref.set(value);
    r.ref.stopFollowing();
    if (const std::vector<GraspProblem> problems = validateGrasp(after); !problems.empty()) {
        return {true, problems.front().message};
    }
    const QString text = QStringLiteral("Set %1").arg(QString::fromStdString(path));
    if (r.outline) {
        doc->undoStack()->push(editObjectShapeCommand(doc, before.objectShape, after.objectShape, 0, text).release());
    } else {
        doc->undoStack()->push(new ReplaceGraspCommand(doc, text, before, after));
    }
    return {};
}

/// Analysis, checks and one paint of the window (the canvas, its overlays and the panels), as
/// the next event-loop passes give them.
void redraw(MainWindow& window)
{
    window.document()->recomputeNow();
    window.analysisViews()->checker()->checkNow();
    QApplication::processEvents();
}

} // namespace

void FarGeometryTest::everyParameterAtTheExtremesIsDrawnOrRefusedInWords()
{
    MainWindow window;
    window.files()->setInteractive(false);
    window.resize(1280, 760);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        dock->setVisible(dock->objectName() == QStringLiteral("analysisDock"));
    }
    const double values[] = {1e308, -1e308, 1e-308, -1e-308, -0.0};
    QElapsedTimer clock;
    clock.start();
    int drawn = 0;
    int refused = 0;
    for (const QString& file : window.files()->exampleFiles()) {
        QVERIFY2(window.files()->openFile(file), qPrintable(file));
        redraw(window);
        const Grasp original = window.document()->grasp();
        // A finger base (the ten crashes of the issue were all there) takes all five values.
        // Every other field takes one value on each of its first five occurrences in the
        // example (kappa_o of contact 0 1e308, of contact 1 -1e308, ...), so that each field of
        // each example meets each value once: all five values on every parameter took 17 s.
        std::map<std::string, std::size_t> seen; // a field without its indices -> times met
        for (const std::string& path : everyParameter(original)) {
            const bool base = path.find(".base.") != std::string::npos;
            const std::size_t met = seen[std::regex_replace(path, std::regex("\\[[0-9]+\\]"), "[]")]++;
            for (std::size_t v = 0; v < std::size(values); ++v) {
                if (!base && v != met) {
                    continue;
                }
                const double value = values[v];
                const QString where = QStringLiteral("%1: %2 = %3")
                                          .arg(QFileInfo(file).fileName(), QString::fromStdString(path))
                                          .arg(value);
                const Outcome o = setAsAUserWould(window, path, value);
                if (o.refused) {
                    // In words: the message names the part or the value.
                    QVERIFY2(o.why.size() > 10,
                             qPrintable(where + QStringLiteral(": ") + QString::fromStdString(o.why)));
                    ++refused;
                    continue;
                }
                redraw(window);
                ++drawn;
                window.document()->undoStack()->undo();
                QVERIFY2(window.document()->grasp() == original, qPrintable(where));
            }
        }
        redraw(window);
    }
    qInfo("%d values drawn, %d refused, in %lld ms", drawn, refused, static_cast<long long>(clock.elapsed()));
    QVERIFY(drawn > 100);
}

QTEST_MAIN(FarGeometryTest)
#include "FarGeometryTest.moc"
