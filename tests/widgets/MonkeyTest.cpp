// The monkey: 10,000 random edits, undos and redos on each example project, in the whole editor
// window (offscreen). Edits are the commands the canvas and the panels push, with the values a
// user could reach (refused values are refused as the panels refuse them), plus real mouse drags
// on the canvas. After every step the analysis is finite or a degenerate verdict with its
// reason; every 25 steps the grasp saves to a text that loads back to it; every 100 steps the
// window is repainted and no number it shows is NaN or infinite;
// at the end, undoing everything gives back the file byte for byte. PREHENSILE_MONKEY_STEPS
// overrides the number of steps; PREHENSILE_MONKEY_TRACE logs each step.
#include "Monkey.h"

#include <QDir>
#include <QTest>
#include <QUndoStack>
#include <random>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

namespace {

int stepsToRun()
{
    const QByteArray env = qgetenv("PREHENSILE_MONKEY_STEPS");
    bool ok = false;
    const int n = env.toInt(&ok);
    return ok && n > 0 ? n : 10000;
}

/// Draws the monkey's choices from a seeded generator.
struct SeededRandom {
    explicit SeededRandom(unsigned seed) : rng(seed) {}
    int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    double normal(double sigma) { return std::normal_distribution<double>(0.0, sigma)(rng); }
    std::mt19937 rng;
};

} // namespace

class MonkeyTest : public QObject {
    Q_OBJECT
private slots:
    void tenThousandRandomStepsThenUndoAll_data();
    void tenThousandRandomStepsThenUndoAll();
};

void MonkeyTest::tenThousandRandomStepsThenUndoAll_data()
{
    QTest::addColumn<QString>("file");
    const QDir projects(QStringLiteral(PREHENSILE_SOURCE_DIR "/projects"));
    const QStringList files = projects.entryList({QStringLiteral("*.grasp.json")}, QDir::Files, QDir::Name);
    QVERIFY(files.size() >= 8);
    for (const QString& f : files) {
        QTest::newRow(qPrintable(f)) << projects.filePath(f);
    }
}

void MonkeyTest::tenThousandRandomStepsThenUndoAll()
{
    QFETCH(QString, file);
    MainWindow window;
    window.files()->setInteractive(false);
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY2(window.files()->openFile(file), qPrintable(window.files()->lastError()));
    window.canvas()->fitToView();
    const QByteArray original = readAll(file);
    QCOMPARE(QByteArray::fromStdString(serializeProject(window.document()->grasp())), original);

    const unsigned seed = static_cast<unsigned>(qHash(QFileInfo(file).fileName()));
    SeededRandom random(seed);
    Monkey<SeededRandom> monkey(window, random);
    const int steps = stepsToRun();
    const bool trace = qEnvironmentVariableIsSet("PREHENSILE_MONKEY_TRACE"); // each step to the log
    GraspDocument* doc = window.document();
    for (int i = 1; i <= steps; ++i) {
        const char* what = monkey.step();
        if (trace) {
            qInfo("step %d: %s", i, what);
        }
        doc->recomputeNow();
        const QString bad = badAnalysis(doc->analysis());
        QVERIFY2(bad.isEmpty(),
                 qPrintable(QStringLiteral("step %1 (%2, seed %3): %4").arg(i).arg(what).arg(seed).arg(bad)));
        if (i % 25 == 0) { // every state the editor reaches saves to a file that opens again
            const LoadResult back = parseProject(serializeProject(doc->grasp()));
            QVERIFY2(back.ok() && *back.grasp == doc->grasp(),
                     qPrintable(QStringLiteral("step %1 (%2, seed %3): the saved text does not load back: %4")
                                    .arg(i)
                                    .arg(what)
                                    .arg(seed)
                                    .arg(QString::fromStdString(back.error.message))));
        }
        if (i % 100 == 0) {
            QApplication::processEvents();
            if (i % 1000 == 0) {
                (void)window.grab(); // paint everything, plots included
            }
            const QString shown = shownNonFinite(window);
            QVERIFY2(
                shown.isEmpty(),
                qPrintable(QStringLiteral("step %1 (%2, seed %3) shows: %4").arg(i).arg(what).arg(seed).arg(shown)));
        }
    }
    qInfo("%s: %d steps, %d undo steps in the history, %zu fingers at the end", qPrintable(QFileInfo(file).fileName()),
          steps, doc->undoStack()->index(), doc->grasp().fingers.size());
    doc->undoStack()->setIndex(0);
    doc->recomputeNow();
    QCOMPARE(QByteArray::fromStdString(serializeProject(doc->grasp())), original);
    QVERIFY(!doc->isModified());
    QApplication::processEvents();
    QVERIFY(shownNonFinite(window).isEmpty());
}

QTEST_MAIN(MonkeyTest)
#include "MonkeyTest.moc"
