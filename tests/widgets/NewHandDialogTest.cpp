// File > New Hand...: the dialog builds a stable, valid hand by default, says why when none
// results, and OK opens the built grasp as a new untitled document.
#include "window/NewHandDialog.h"
#include "document/GraspDocument.h"
#include "window/FileController.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QtTest>

using namespace prehensile;
using namespace prehensile::widgets;

class NewHandDialogTest : public QObject {
    Q_OBJECT
private slots:
    void theDefaultHandIsStableAndValidAndOkIsEnabled()
    {
        NewHandDialog dialog;
        dialog.rebuild();
        QVERIFY2(dialog.result().ok(), dialog.result().error.c_str());
        QVERIFY(dialog.result().grasp->palm.has_value());
        QCOMPARE(dialog.result().grasp->fingers.size(), std::size_t{3});
        QCOMPARE(dialog.spec().contactModel, ContactModel::Rolling);
        auto* buttons = dialog.findChild<QDialogButtonBox*>();
        QVERIFY(buttons->button(QDialogButtonBox::Ok)->isEnabled());
        auto* verdict = dialog.findChild<QLabel*>(QStringLiteral("newHandVerdict"));
        QVERIFY2(verdict->text().startsWith(QStringLiteral("Stable and layout-valid")), qPrintable(verdict->text()));
    }

    void aFrictionlessDiscSaysWhyAndOkIsDisabled()
    {
        NewHandDialog dialog;
        const QList<QComboBox*> boxes = dialog.findChildren<QComboBox*>();
        QComboBox* model = nullptr;
        for (QComboBox* b : boxes) {
            if (b->count() == 3 && b->itemText(1) == QStringLiteral("Rolling")) {
                model = b;
            }
        }
        QVERIFY(model != nullptr);
        model->setCurrentIndex(0); // sliding
        dialog.rebuild();
        QVERIFY(!dialog.result().ok());
        auto* buttons = dialog.findChild<QDialogButtonBox*>();
        QVERIFY(!buttons->button(QDialogButtonBox::Ok)->isEnabled());
        auto* verdict = dialog.findChild<QLabel*>(QStringLiteral("newHandVerdict"));
        QVERIFY2(verdict->text().contains(QStringLiteral("rolling or sticking contacts with friction")),
                 qPrintable(verdict->text()));
    }

    void theBuiltGraspOpensAsANewUntitledDocument()
    {
        GraspDocument document;
        QWidget window;
        FileController files(&document, &window);
        files.setInteractive(false);
        NewHandDialog dialog;
        dialog.rebuild();
        QVERIFY(dialog.result().ok());
        QVERIFY(files.newDocumentFrom(*dialog.result().grasp, QStringLiteral("New hand")));
        QCOMPARE(document.grasp(), *dialog.result().grasp);
        QVERIFY(document.filePath().isEmpty());
        QVERIFY(!document.isModified());
    }
};

QTEST_MAIN(NewHandDialogTest)
#include "NewHandDialogTest.moc"
