// The main window at the two sizes designers use (1680x1050 and 1280x800), light and dark: no
// widget smaller than its minimum size hint (a clipped spin box, a squashed button), no two
// widgets of one layout overlapping, the three eigenvalues in view without scrolling, the canvas
// the largest area, no horizontal scrolling in the Properties panel. Each state is saved as a
// screenshot (PREHENSILE_LAYOUT_SHOTS: the folder, else a temporary one).
#include "WidgetTestSupport.h"

#include "canvas/GraspCanvas.h"
#include "commands/ValueCommands.h"
#include "document/GraspDocument.h"
#include "panels/plots/EigenvaluePlot.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFontMetrics>
#include <QLabel>
#include <QLayout>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <qcustomplot.h>

using namespace prehensile;
using namespace prehensile::widgets;

namespace {

/// Shown, with a size. The docks of one tab group are all shown, the current one raised over the
/// others, so the widgets of every tab are checked whichever is raised.
bool onScreen(const QWidget* w)
{
    return w->isVisible() && w->width() > 0 && w->height() > 0;
}

/// The controls that must never be drawn smaller than they ask for.
bool isControl(const QWidget* w)
{
    if (w->objectName().startsWith(QStringLiteral("qt_"))) {
        return false; // Qt's own parts (a dock's title buttons, drawn by its style at the title's size)
    }
    if (qobject_cast<const QAbstractSpinBox*>(w) != nullptr || qobject_cast<const QComboBox*>(w) != nullptr ||
        qobject_cast<const QAbstractButton*>(w) != nullptr || qobject_cast<const QLineEdit*>(w) != nullptr) {
        // The line edit inside a spin box or a combo box is sized by it.
        return qobject_cast<const QLineEdit*>(w) == nullptr ||
               (qobject_cast<const QAbstractSpinBox*>(w->parentWidget()) == nullptr &&
                qobject_cast<const QComboBox*>(w->parentWidget()) == nullptr);
    }
    if (const auto* label = qobject_cast<const QLabel*>(w)) {
        return !label->wordWrap() && !label->text().isEmpty() && label->pixmap().isNull();
    }
    return false;
}

QString describe(const QWidget* w)
{
    QString name = w->objectName();
    for (const QWidget* p = w->parentWidget(); p != nullptr && name.size() < 160; p = p->parentWidget()) {
        if (!p->objectName().isEmpty()) {
            name = p->objectName() + QLatin1Char('/') + name;
        }
    }
    QString text;
    if (const auto* b = qobject_cast<const QAbstractButton*>(w)) {
        text = b->text();
    } else if (const auto* l = qobject_cast<const QLabel*>(w)) {
        text = l->text().left(40);
    }
    return QStringLiteral("%1 %2 \"%3\"").arg(QString::fromLatin1(w->metaObject()->className()), name, text);
}

/// Everything wrong with the layout as it is shown now.
QStringList layoutProblems(QMainWindow& window)
{
    QStringList problems;
    for (QWidget* w : window.findChildren<QWidget*>()) {
        if (!onScreen(w)) {
            continue;
        }
        if (isControl(w)) {
            const QSize hint = w->minimumSizeHint();
            if (w->width() < hint.width() || w->height() < hint.height()) {
                problems << QStringLiteral("clipped: %1 is %2x%3, needs %4x%5")
                                .arg(describe(w))
                                .arg(w->width())
                                .arg(w->height())
                                .arg(hint.width())
                                .arg(hint.height());
            }
        }
        // Table cells show their whole text (no "0.00643..." elided).
        if (const auto* table = qobject_cast<const QTableWidget*>(w)) {
            const QFontMetrics metrics(table->font());
            for (int r = 0; r < table->rowCount(); ++r) {
                for (int c = 0; c < table->columnCount(); ++c) {
                    const QTableWidgetItem* item = table->item(r, c);
                    if (item == nullptr || table->isColumnHidden(c)) {
                        continue;
                    }
                    const int needed = metrics.horizontalAdvance(item->text()) + 6; // the cell's margins (focus frame)
                    if (needed > table->columnWidth(c)) {
                        problems << QStringLiteral("elided: %1 cell (%2, %3) \"%4\" needs %5 px, has %6")
                                        .arg(describe(w))
                                        .arg(r)
                                        .arg(c)
                                        .arg(item->text())
                                        .arg(needed)
                                        .arg(table->columnWidth(c));
                    }
                }
            }
        }
        // Widgets placed by one layout do not overlap.
        if (QLayout* layout = w->layout()) {
            QList<QWidget*> placed;
            for (int i = 0; i < layout->count(); ++i) {
                if (QWidget* c = layout->itemAt(i)->widget(); c != nullptr && onScreen(c)) {
                    placed << c;
                }
            }
            for (QLayout* nested : w->findChildren<QLayout*>()) {
                if (nested->parentWidget() != w || nested == layout) {
                    continue;
                }
                for (int i = 0; i < nested->count(); ++i) {
                    if (QWidget* c = nested->itemAt(i)->widget(); c != nullptr && onScreen(c) && !placed.contains(c)) {
                        placed << c;
                    }
                }
            }
            for (int a = 0; a < placed.size(); ++a) {
                for (int b = a + 1; b < placed.size(); ++b) {
                    const QRect overlap = placed[a]->geometry() & placed[b]->geometry();
                    if (overlap.width() > 1 && overlap.height() > 1) {
                        problems << QStringLiteral("overlap: %1 and %2").arg(describe(placed[a]), describe(placed[b]));
                    }
                }
            }
        }
    }
    return problems;
}

QString shotFolder(QTemporaryDir& temporary)
{
    const QString asked = qEnvironmentVariable("PREHENSILE_LAYOUT_SHOTS");
    if (!asked.isEmpty()) {
        QDir().mkpath(asked);
        return asked;
    }
    return temporary.path();
}

} // namespace

class WindowLayoutTest : public QObject {
    Q_OBJECT
private slots:
    void theWindowFitsAtBothSizesInBothThemes_data();
    void theWindowFitsAtBothSizesInBothThemes();
    void panelsBehindADockTabRefreshWhenTheirTabIsSelected();
};

void WindowLayoutTest::theWindowFitsAtBothSizesInBothThemes_data()
{
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<bool>("dark");
    QTest::newRow("1680x1050 light") << 1680 << 1050 << false;
    QTest::newRow("1680x1050 dark") << 1680 << 1050 << true;
    QTest::newRow("1280x800 light") << 1280 << 800 << false;
    QTest::newRow("1280x800 dark") << 1280 << 800 << true;
}

void WindowLayoutTest::theWindowFitsAtBothSizesInBothThemes()
{
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(bool, dark);
    QTemporaryDir temporary;
    const QString shots = shotFolder(temporary);
    MainWindow window;
    window.files()->setInteractive(false);
    window.setDarkTheme(dark);
    window.openPaperExample();
    window.resize(width, height);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.arrangeDocks(); // the default arrangement, whatever an earlier test left in the settings
    QTest::qWait(50);
    // Every tab of every dock group, raised in turn, is checked.
    const QString stem = QStringLiteral("%1/layout-%2x%3-%4")
                             .arg(shots)
                             .arg(width)
                             .arg(height)
                             .arg(dark ? QStringLiteral("dark") : QStringLiteral("light"));
    QStringList problems;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        dock->raise();
        QTest::qWait(10);
        for (const QString& p : layoutProblems(window)) {
            if (!problems.contains(p)) {
                problems << p;
            }
        }
        QVERIFY(window.grab().save(stem + QLatin1Char('-') + dock->objectName() + QStringLiteral(".png")));
    }
    window.arrangeDocks();
    QTest::qWait(10);
    QVERIFY(window.grab().save(stem + QStringLiteral(".png")));
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));

    // The three eigenvalues in view: the table lies inside the Analysis scroll area's viewport.
    auto* eigen = window.findChild<QTableWidget*>(QStringLiteral("eigen"));
    QVERIFY(eigen != nullptr && onScreen(eigen));
    QScrollArea* scroll = nullptr;
    for (QWidget* p = eigen->parentWidget(); p != nullptr && scroll == nullptr; p = p->parentWidget()) {
        scroll = qobject_cast<QScrollArea*>(p);
    }
    QVERIFY(scroll != nullptr);
    const QRect table(eigen->mapTo(scroll->viewport(), QPoint(0, 0)), eigen->size());
    QVERIFY2(scroll->viewport()->rect().contains(table),
             qPrintable(QStringLiteral("eigenvalue table at y %1..%2, viewport %3 high")
                            .arg(table.top())
                            .arg(table.bottom())
                            .arg(scroll->viewport()->height())));
    QVERIFY(eigen->verticalScrollBar()->maximum() == 0); // all three rows shown

    // The canvas is the largest area.
    auto* canvas = window.findChild<GraspCanvas*>();
    const int canvasArea = canvas->width() * canvas->height();
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        if (onScreen(dock)) {
            QVERIFY2(dock->width() * dock->height() < canvasArea,
                     qPrintable(QStringLiteral("%1 is %2x%3, the canvas %4x%5")
                                    .arg(dock->objectName())
                                    .arg(dock->width())
                                    .arg(dock->height())
                                    .arg(canvas->width())
                                    .arg(canvas->height())));
        }
    }

    // No horizontal scrolling in the Properties panel.
    auto* properties = window.findChild<QDockWidget*>(QStringLiteral("propertiesDock"));
    for (QAbstractScrollArea* area : properties->findChildren<QAbstractScrollArea*>()) {
        if (qobject_cast<QScrollArea*>(area) != nullptr) {
            QVERIFY2(!area->horizontalScrollBar()->isVisible(), "the Properties panel scrolls sideways");
        }
    }
}

namespace {

/// The tick labels of the eigenvalue plot: each names its eigenvalue's value.
QStringList eigenvalueTicks(EigenvaluePlot* plot)
{
    auto ticker = plot->plot()->xAxis->ticker().dynamicCast<QCPAxisTickerText>();
    return ticker ? QStringList(ticker->ticks().values()) : QStringList();
}

/// The text of the Value column of the sensitivity table's rows, as drawn (not through the
/// table's accessors, which bring it up to date).
QStringList sensitivityValues(QWidget* sensitivityTable)
{
    QStringList values;
    auto* table = sensitivityTable->findChild<QTableWidget*>();
    for (int r = 0; table != nullptr && r < table->rowCount(); ++r) {
        values << (table->item(r, 1) != nullptr ? table->item(r, 1)->text() : QString());
    }
    return values;
}

} // namespace

// The docks of one tab group are all "visible" to Qt, the current one raised over the others: the
// plots and the sensitivities behind the Checks tab must not be redrawn per edit (a drag), and must
// show the current grasp as soon as their tab is selected.
void WindowLayoutTest::panelsBehindADockTabRefreshWhenTheirTabIsSelected()
{
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    window.resize(1680, 1050);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.arrangeDocks(); // Checks raised over Equilibrium, Sensitivities and Plots
    QTest::qWait(50);
    auto* plot = window.findChild<EigenvaluePlot*>(QStringLiteral("eigenvaluePlot"));
    auto* sensitivities = window.findChild<QWidget*>(QStringLiteral("sensitivityTable"));
    QVERIFY(plot != nullptr && sensitivities != nullptr);
    QVERIFY(plot->isVisible()); // what isVisible() says behind a tab: the reason for visibleRegion()
    QVERIFY(plot->visibleRegion().isEmpty());

    // The first raise fills both views; back behind the tab, they keep what they show.
    for (const char* name : {"plotsDock", "sensitivityDock"}) {
        window.findChild<QDockWidget*>(QString::fromLatin1(name))->raise();
        QTest::qWait(20);
    }
    window.findChild<QDockWidget*>(QStringLiteral("checksDock"))->raise();
    QTest::qWait(20);
    const QStringList ticksBefore = eigenvalueTicks(plot);
    const QStringList valuesBefore = sensitivityValues(sensitivities);
    QCOMPARE(ticksBefore.size(), 3);
    QVERIFY(!valuesBefore.isEmpty());

    // An edit that changes every eigenvalue and sensitivity: a flatter first link pad.
    GraspDocument* doc = window.document();
    int finger = 0;
    int joint = 0;
    while (doc->grasp().fingers[finger].joints[joint].link.contacts.empty()) {
        ++joint;
    }
    const Contact before = doc->grasp().fingers[finger].joints[joint].link.contacts[0];
    Contact after = before;
    after.kappaFinger = before.kappaFinger + 40.0;
    doc->undoStack()->push(editContactCommand(doc, GraspRef::contactRef(finger, joint, 0), before, after).release());
    doc->recomputeNow();
    QTest::qWait(200); // longer than the sensitivity table's pause
    QCOMPARE(eigenvalueTicks(plot), ticksBefore);
    QCOMPARE(sensitivityValues(sensitivities), valuesBefore);

    // Selecting each tab brings its view up to date at once (no pause to wait for).
    window.findChild<QDockWidget*>(QStringLiteral("plotsDock"))->raise();
    QCoreApplication::processEvents();
    const QStringList ticksAfter = eigenvalueTicks(plot);
    QCOMPARE(ticksAfter.size(), 3);
    QVERIFY2(ticksAfter != ticksBefore, qPrintable(ticksAfter.join(QStringLiteral(" | "))));
    const QString lambda1 = QString::number(doc->analysis().eigenvalues(0), 'g', 4);
    QVERIFY2(ticksAfter.first().contains(lambda1), qPrintable(ticksAfter.first() + QStringLiteral(" / ") + lambda1));
    window.findChild<QDockWidget*>(QStringLiteral("sensitivityDock"))->raise();
    QCoreApplication::processEvents();
    QVERIFY(sensitivityValues(sensitivities) != valuesBefore);
}

QTEST_MAIN(WindowLayoutTest)
#include "WindowLayoutTest.moc"
