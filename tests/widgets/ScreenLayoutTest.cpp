// The window on the screens designers have (tests/widgets/screens.json: 1280x800, 1366x768,
// 1680x1050 and 1920x1080 side by side on the offscreen platform): the first window and View >
// Reset Layout fit the screen, status bar and dock tabs included; the verdict, the three
// eigenvalues and H^fs are in view without scrolling; the toolbar and the Optimise dock stay
// where they are while the mouse works them.
#include "WidgetTestSupport.h"

#include "commands/ReplaceGraspCommand.h"
#include "document/GraspDocument.h"
#include "panels/AnalysisPanel.h"
#include "panels/ChecksPanel.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QDockWidget>
#include <QLineEdit>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>

using namespace prehensile;
using namespace prehensile::widgets;

class ScreenLayoutTest : public QObject {
    Q_OBJECT
private slots:
    void init();
    void theFirstWindowFitsThePrimaryScreen();
    void resetLayoutFitsEachScreen_data();
    void resetLayoutFitsEachScreen();
    void theVerdictEigenvaluesAndStiffnessAreInViewWithoutScrolling_data();
    void theVerdictEigenvaluesAndStiffnessAreInViewWithoutScrolling();
    void toolbarButtonsStayPutWhateverTheUndoTextSays();
    void everyFieldShowsItsWholeValueAndUnit();
    void theOptimiseDockKeepsItsPlaceAsParametersAreAdded();
};

namespace {

QScreen* screenNamed(const QString& name)
{
    for (QScreen* s : QGuiApplication::screens()) {
        if (s->name() == name) {
            return s;
        }
    }
    return nullptr;
}

/// Whether `w` lies inside `area` (global coordinates).
bool insideOf(const QWidget* w, const QRect& area)
{
    return area.contains(QRect(w->mapToGlobal(QPoint(0, 0)), w->size()));
}

/// What of the window lies outside the screen's available area: the frame, the status bar and
/// every dock's tab bar.
QStringList offScreen(MainWindow& window, const QRect& area)
{
    QStringList off;
    if (!area.contains(window.frameGeometry())) {
        off << QStringLiteral("the window %1,%2 %3x%4")
                   .arg(window.frameGeometry().x())
                   .arg(window.frameGeometry().y())
                   .arg(window.frameGeometry().width())
                   .arg(window.frameGeometry().height());
    }
    if (!insideOf(window.statusBar(), area)) {
        off << QStringLiteral("the status bar");
    }
    for (QTabBar* tabs : window.findChildren<QTabBar*>()) {
        // The dock layout parks the tab bars it does not use above the window's top left.
        const bool used = tabs->count() > 1 && tabs->mapTo(&window, QPoint(0, 0)).y() >= 0;
        if (tabs->isVisible() && used && !insideOf(tabs, area)) {
            off << QStringLiteral("a dock tab bar at y %1").arg(tabs->mapToGlobal(QPoint(0, 0)).y());
        }
    }
    return off;
}

/// Shows the window on `screen` and waits for it.
bool showOn(MainWindow& window, QScreen* screen)
{
    window.setScreen(screen);
    window.move(screen->availableGeometry().topLeft());
    window.show();
    return QTest::qWaitForWindowExposed(&window);
}

void resetLayout(MainWindow& window)
{
    window.findChild<QAction*>(QStringLiteral("resetLayoutAction"))->trigger();
    QTest::qWait(20);
}

} // namespace

void ScreenLayoutTest::init()
{
    QSettings().clear(); // a first start: no remembered geometry or arrangement
}

void ScreenLayoutTest::theFirstWindowFitsThePrimaryScreen()
{
    QScreen* primary = QGuiApplication::primaryScreen();
    QCOMPARE(primary->name(), QStringLiteral("1280x800")); // tests/widgets/screens.json
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTest::qWait(20);
    const QStringList off = offScreen(window, primary->availableGeometry());
    QVERIFY2(off.isEmpty(), qPrintable(off.join(QStringLiteral(", "))));
    QVERIFY(window.height() >= primary->availableGeometry().height() - 40); // and it uses the screen
}

void ScreenLayoutTest::resetLayoutFitsEachScreen_data()
{
    QTest::addColumn<QString>("screen");
    for (const char* name : {"1280x800", "1366x768", "1680x1050", "1920x1080"}) {
        QTest::newRow(name) << QString::fromLatin1(name);
    }
}

void ScreenLayoutTest::resetLayoutFitsEachScreen()
{
    QFETCH(QString, screen);
    QScreen* s = screenNamed(screen);
    QVERIFY(s != nullptr);
    const QRect area = s->availableGeometry();
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    QVERIFY(showOn(window, s));
    resetLayout(window);
    QStringList off = offScreen(window, area);
    QVERIFY2(off.isEmpty(), qPrintable(off.join(QStringLiteral(", "))));
    // A window as large as the screen stays on it (it grew to 972 px on a 1280 x 800 screen).
    window.setGeometry(area);
    QTest::qWait(20);
    resetLayout(window);
    off = offScreen(window, area);
    QVERIFY2(off.isEmpty(), qPrintable(off.join(QStringLiteral(", "))));
    // The default size again: the preferred one, or the whole screen where that is smaller.
    const QSize frame = window.frameGeometry().size() - window.size();
    QCOMPARE(window.frameGeometry().size(), (MainWindow::preferredSize + frame).boundedTo(area.size()));
}

void ScreenLayoutTest::theVerdictEigenvaluesAndStiffnessAreInViewWithoutScrolling_data()
{
    QTest::addColumn<QString>("screen");
    QTest::addColumn<QString>("file");
    for (const char* name : {"1280x800", "1366x768"}) {
        for (const char* example :
             {"paper-example", "paper-example-under-gravity", "five-finger-hand", "unstable-squeeze", "rigid-pinch"}) {
            QTest::newRow(
                qPrintable(QStringLiteral("%1 %2").arg(QString::fromLatin1(name), QString::fromLatin1(example))))
                << QString::fromLatin1(name)
                << QStringLiteral(PREHENSILE_SOURCE_DIR "/projects/%1.grasp.json").arg(QString::fromLatin1(example));
        }
    }
}

void ScreenLayoutTest::theVerdictEigenvaluesAndStiffnessAreInViewWithoutScrolling()
{
    QFETCH(QString, screen);
    QFETCH(QString, file);
    QScreen* s = screenNamed(screen);
    QVERIFY(s != nullptr);
    MainWindow window;
    window.files()->setInteractive(false);
    QVERIFY(window.files()->openFile(file));
    QVERIFY(showOn(window, s));
    resetLayout(window);
    window.document()->recomputeNow();
    QTest::qWait(ChecksPanel::coalesceMs + 30);
    AnalysisPanel* panel = window.analysisPanel();
    auto* scroll = panel->findChild<QScrollArea*>();
    QVERIFY(scroll != nullptr);
    const QRect viewport(scroll->viewport()->mapTo(panel, QPoint(0, 0)), scroll->viewport()->size());
    auto shown = [&](const char* name) {
        auto* w = panel->findChild<QWidget*>(QString::fromLatin1(name));
        return w != nullptr && w->isVisible() ? QRect(w->mapTo(panel, QPoint(0, 0)), w->size()) : QRect();
    };
    const QRect banner = shown("verdictBanner");
    QVERIFY(!banner.isEmpty() && panel->rect().contains(banner));
    for (const char* table : {"eigen", "stiffness"}) {
        const QRect r = shown(table);
        QVERIFY2(!r.isEmpty() && viewport.contains(r), qPrintable(QStringLiteral("%1 at y %2..%3, the viewport %4..%5")
                                                                      .arg(QString::fromLatin1(table))
                                                                      .arg(r.top())
                                                                      .arg(r.bottom())
                                                                      .arg(viewport.top())
                                                                      .arg(viewport.bottom())));
    }
    // An empty Checks list takes no room.
    auto* list = window.findChild<QTreeWidget*>(QStringLiteral("checksList"));
    QVERIFY(list != nullptr);
    QCOMPARE(list->isVisible(), list->topLevelItemCount() > 0);
}

void ScreenLayoutTest::toolbarButtonsStayPutWhateverTheUndoTextSays()
{
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    QVERIFY(showOn(window, screenNamed(QStringLiteral("1280x800"))));
    auto* bar = window.findChild<QToolBar*>(QStringLiteral("mainToolBar"));
    QVERIFY(bar != nullptr);
    QList<QWidget*> buttons;
    for (QAction* a : bar->actions()) {
        if (!a->isSeparator()) {
            buttons << bar->widgetForAction(a);
        }
    }
    auto positions = [&] {
        QApplication::processEvents();
        QList<QRect> r;
        for (QWidget* b : buttons) {
            r << b->geometry();
        }
        return r;
    };
    const QList<QRect> before = positions();
    GraspDocument* doc = window.document();
    const Grasp g = doc->grasp();
    for (const QString& text :
         {QStringLiteral("Set x"), QStringLiteral("Set fingers[1].joints[2].contacts[0].surface_stiffness.x_zeta")}) {
        doc->undoStack()->push(new ReplaceGraspCommand(doc, text, g, g));
        QCOMPARE(positions(), before);
        // The command is named in the tooltip.
        auto* undo = bar->widgetForAction(bar->actions().at(3));
        QVERIFY2(undo->toolTip().contains(text), qPrintable(undo->toolTip()));
        doc->undoStack()->undo();
        QCOMPARE(positions(), before);
        doc->undoStack()->redo();
    }
}

void ScreenLayoutTest::theOptimiseDockKeepsItsPlaceAsParametersAreAdded()
{
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    QScreen* screen = screenNamed(QStringLiteral("1680x1050"));
    QVERIFY(showOn(window, screen));
    window.setGeometry(screen->availableGeometry());
    QTest::qWait(20);
    window.arrangeDocks();
    auto* dock = window.findChild<QDockWidget*>(QStringLiteral("optimiseDock"));
    dock->raise();
    QTest::qWait(20);
    QPushButton* from = nullptr;
    for (QPushButton* b : dock->findChildren<QPushButton*>()) {
        if (b->text() == QStringLiteral("From selection")) {
            from = b;
        }
    }
    QVERIFY(from != nullptr);
    const QRect dockBefore = dock->geometry();
    const QPoint buttonBefore = from->mapTo(&window, QPoint(0, 0));
    GraspDocument* doc = window.document();
    // Four clicks at the same spot, each with another part selected: each lands on the button.
    const GraspRef parts[] = {GraspRef::contactRef(0, 1, 0), GraspRef::contactRef(1, 1, 0), GraspRef::jointRef(0, 0),
                              GraspRef::fingerRef(1)};
    for (const GraspRef& part : parts) {
        QVERIFY(doc->isValidRef(part));
        doc->setSelection(part);
        QWidget* hit = window.childAt(buttonBefore + QPoint(from->width() / 2, from->height() / 2));
        QCOMPARE(hit, static_cast<QWidget*>(from));
        QTest::mouseClick(hit, Qt::LeftButton, {}, QPoint(from->width() / 2, from->height() / 2));
        QTest::qWait(20);
        QCOMPARE(dock->geometry(), dockBefore);
        QCOMPARE(from->mapTo(&window, QPoint(0, 0)), buttonBefore);
    }
}

// "Nm/ra": a unit cut off in a field. On each page of the Properties panel, every number field's
// text (the value and its unit) fits inside it.
void ScreenLayoutTest::everyFieldShowsItsWholeValueAndUnit()
{
    MainWindow window;
    window.files()->setInteractive(false);
    window.openPaperExample();
    QVERIFY(showOn(window, screenNamed(QStringLiteral("1280x800"))));
    resetLayout(window);
    GraspDocument* doc = window.document();
    auto* properties = window.findChild<QDockWidget*>(QStringLiteral("propertiesDock"));
    QStringList cut;
    for (const GraspRef& part :
         {GraspRef::object(), GraspRef::fingerRef(0), GraspRef::jointRef(0, 0), GraspRef::contactRef(0, 1, 0)}) {
        QVERIFY(doc->isValidRef(part));
        doc->setSelection(part);
        QTest::qWait(20);
        for (QAbstractSpinBox* box : properties->findChildren<QAbstractSpinBox*>()) {
            if (!box->isVisible()) {
                continue;
            }
            auto* edit = box->findChild<QLineEdit*>();
            const int needed = edit->fontMetrics().horizontalAdvance(edit->text()) + 4; // the edit's margins
            if (edit->width() < needed) {
                cut << QStringLiteral("\"%1\" needs %2 px, has %3").arg(edit->text()).arg(needed).arg(edit->width());
            }
        }
    }
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QStringLiteral(", "))));
}

QTEST_MAIN(ScreenLayoutTest)
#include "ScreenLayoutTest.moc"
