// What the window shows follows what is: the canvas badge and the Analysis banner read the same
// verdict, and a hover tooltip goes with the part it was about.
#include "WidgetTestSupport.h"

#include "canvas/GraspCanvas.h"
#include "commands/ReplaceGraspCommand.h"
#include "document/GraspDocument.h"
#include "panels/AnalysisPanel.h"
#include "window/EditController.h"
#include "window/FileController.h"
#include "window/MainWindow.h"
#include "window/StatusBar.h"

#include <QApplication>
#include <QCheckBox>
#include <QTest>
#include <QToolTip>
#include <QUndoStack>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;

class ShownStateTest : public QObject {
    Q_OBJECT
private slots:
    void theBadgeAndTheBannerReadTheSameVerdict();
    void aHoverTooltipGoesWithTheContactItNames();
    void aLongStatusMessageIsCutAfterAWord();
};

namespace {

/// The window with the paper example, shown and active.
bool shownWindow(MainWindow& window)
{
    window.files()->setInteractive(false);
    window.openPaperExample();
    window.resize(1280, 800);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        return false;
    }
    window.activateWindow();
    return QTest::qWaitForWindowActive(&window);
}

} // namespace

void ShownStateTest::theBadgeAndTheBannerReadTheSameVerdict()
{
    MainWindow window;
    QVERIFY(shownWindow(window));
    GraspDocument* doc = window.document();
    const Grasp stable = doc->grasp();
    // A grasp without an analysis (no contact left): the banner said NO ANALYSIS, the badge
    // DEGENERATE.
    Grasp bare = stable;
    for (Finger& f : bare.fingers) {
        f.baseContacts.clear();
        for (Joint& j : f.joints) {
            j.link.contacts.clear();
        }
    }
    for (const Grasp& g : {stable, bare}) {
        doc->undoStack()->push(new ReplaceGraspCommand(doc, QStringLiteral("Replace"), doc->grasp(), g));
        doc->recomputeNow();
        QTest::qWait(20);
        QVERIFY(!window.analysisPanel()->bannerText().isEmpty());
        QCOMPARE(window.canvas()->badgeText(), window.analysisPanel()->bannerText());
    }
    QCOMPARE(window.canvas()->badgeText(), QStringLiteral("NO ANALYSIS"));
}

void ShownStateTest::aHoverTooltipGoesWithTheContactItNames()
{
    MainWindow window;
    QVERIFY(shownWindow(window));
    GraspDocument* doc = window.document();
    GraspCanvas* canvas = window.canvas();
    canvas->fitToView();
    doc->recomputeNow();
    QTest::qWait(20);
    // The sensitivity arrows start at the contacts: hovering a contact shows their tooltip.
    window.findChild<QCheckBox*>(QStringLiteral("sensitivityArrows"))->setChecked(true);
    const GraspRef contact = GraspRef::contactRef(0, 1, 0);
    QVERIFY(doc->isValidRef(contact));
    const std::optional<QPointF> at = canvas->grabPoint(contact);
    QVERIFY(at.has_value());
    QTest::mouseMove(canvas, at->toPoint());
    QTest::qWait(20);
    QVERIFY(QToolTip::isVisible());
    QVERIFY2(QToolTip::text().contains(QStringLiteral("fingers[0].joints[1].contacts[0]")),
             qPrintable(QToolTip::text()));
    // The contact is deleted (the mouse does not move): its tooltip goes with it.
    doc->setSelection(contact);
    window.edits()->removeSelected();
    doc->recomputeNow();
    QTest::qWait(400); // QToolTip fades out in 300 ms
    QVERIFY2(!QToolTip::isVisible(), qPrintable(QToolTip::text()));
}

// A status message longer than the room beside the cursor position, the zoom and the verdict
// is drawn cut after a whole word, with an ellipsis, the whole of it in the tooltip (it was cut
// mid-word).
void ShownStateTest::aLongStatusMessageIsCutAfterAWord()
{
    MainWindow window;
    QVERIFY(shownWindow(window));
    auto* bar = qobject_cast<StatusBar*>(window.statusBar());
    QVERIFY(bar != nullptr);
    const QString shortMessage = QStringLiteral("Hand closed onto the object");
    bar->showMessage(shortMessage);
    QCOMPARE(bar->shownMessage(bar->messageWidth()), shortMessage);
    QVERIFY(bar->toolTip().isEmpty());

    QString message;
    for (int k = 0; k < 12; ++k) {
        message += QStringLiteral("fingers[%1].joints[1].contacts[0]: cannot reach the outline; ").arg(k);
    }
    message = message.trimmed();
    bar->showMessage(message);
    QCOMPARE(bar->currentMessage(), message);
    const int width = bar->messageWidth();
    QVERIFY(width > 200);
    const QString shown = bar->shownMessage(width);
    QVERIFY2(shown.endsWith(QStringLiteral("…")), qPrintable(shown));
    QVERIFY(bar->fontMetrics().horizontalAdvance(shown) <= width);
    QString head = shown;
    head.chop(1);
    QVERIFY2(message.startsWith(head), qPrintable(shown));
    // Cut after a word: what follows in the message is a space, or the punctuation before it.
    const QString rest = message.mid(head.size());
    QVERIFY2(rest.startsWith(QLatin1Char(' ')) || rest.startsWith(QStringLiteral("; ")) ||
                 rest.startsWith(QStringLiteral(": ")),
             qPrintable(shown));
    QCOMPARE(bar->toolTip(), message);
    // The room ends at the permanent widgets: the verdict label is right of it.
    auto* verdict = bar->findChild<QWidget*>(QStringLiteral("statusVerdict"));
    QVERIFY(verdict != nullptr && verdict->x() > width);
}

QTEST_MAIN(ShownStateTest)
#include "ShownStateTest.moc"
