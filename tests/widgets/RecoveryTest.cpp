// Autosave and crash recovery: the recovery file follows the unsaved state of the document, a
// session that died leaves an entry the next start finds (a real crash: a child process killed
// with SIGKILL), live sessions are left alone, and the window restores, discards or keeps the
// work as chosen; a damaged recovery file is reported, never crashes and is not deleted unasked.
#include "WidgetTestSupport.h"

#include "commands/ValueCommands.h"
#include "document/AutosaveController.h"
#include "document/ExampleGrasps.h"
#include "document/RecoveryStore.h"
#include "io/ProjectFile.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>

using namespace prehensile;
using namespace prehensile::widgets;
using namespace prehensile::widgets::test;
using namespace std::chrono_literals;

namespace {

constexpr char childModeVariable[] = "PREHENSILE_RECOVERY_TEST_CHILD";
constexpr char childFolderVariable[] = "PREHENSILE_RECOVERY_TEST_FOLDER";
constexpr double childEdit = 0.125; ///< rad added to finger 0, joint 0 by the child session

/// One undoable edit, as the canvas makes it: turns finger 0, joint 0 by `delta`.
void turnJoint(GraspDocument& doc, double delta)
{
    const double q = doc.grasp().fingers.at(0).joints.at(0).initialValue;
    doc.undoStack()->push(moveJointCommand(&doc, 0, 0, q, q + delta).release());
}

void openPaperExample(GraspDocument& doc)
{
    QString error;
    if (!QFileInfo::exists(paperExamplePath()) || !doc.load(paperExamplePath(), &error)) {
        doc.reset(ExampleGrasps::paperExample());
    }
}

QJsonObject readJson(const QString& path)
{
    return QJsonDocument::fromJson(readAll(path)).object();
}

int milliseconds(std::chrono::milliseconds d)
{
    return static_cast<int>(d.count());
}

bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

/// A copy of the paper example the test may overwrite.
QString copyOfPaperExample(const QTemporaryDir& dir)
{
    const QString path = dir.filePath(QStringLiteral("mine.grasp.json"));
    GraspDocument doc;
    openPaperExample(doc);
    QString error;
    return doc.save(path, &error) ? QFileInfo(path).absoluteFilePath() : QString();
}

/// An orphan as a session leaves it when it dies before its lock is taken over: a recovery
/// file whose lock is gone. Returns its path.
QString leaveOrphan(const QString& folder, const Grasp& grasp, const QString& originalPath, const QString& name)
{
    RecoveryStore session(folder);
    if (!session.write(grasp, originalPath, name)) {
        return {};
    }
    return session.recoveryPath(); // ~RecoveryStore releases the lock and keeps the file
}

/// Runs this executable as an editor session (see runChildSession) in `folder`.
void startChild(QProcess& child, const char* mode, const QString& folder)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QString::fromLatin1(childModeVariable), QString::fromLatin1(mode));
    env.insert(QString::fromLatin1(childFolderVariable), folder);
    child.setProcessEnvironment(env);
    child.setProgram(QCoreApplication::applicationFilePath());
    child.start();
}

QString readChildLine(QProcess& child)
{
    while (!child.canReadLine() && child.waitForReadyRead(30000)) {
    }
    return QString::fromLocal8Bit(child.readLine()).trimmed();
}

} // namespace

/// The child process: an editor session that opens the paper example, makes one edit, autosaves,
/// prints its recovery file path and then, in "crash" mode, dies at once by SIGKILL (no destructor
/// runs, the lock file stays behind), or in "hold" mode stays alive until it is killed.
static int runChildSession(int argc, char** argv, const QByteArray& mode)
{
    QCoreApplication app(argc, argv);
    auto* doc = new GraspDocument; // never deleted: a crash cleans nothing up
    openPaperExample(*doc);
    turnJoint(*doc, childEdit);
    auto* autosave = new AutosaveController(doc, qEnvironmentVariable(childFolderVariable));
    autosave->start();
    if (!autosave->autosaveNow()) {
        std::fprintf(stderr, "child session: autosave failed\n");
        return 3;
    }
    std::printf("%s\n", autosave->store().recoveryPath().toLocal8Bit().constData());
    std::fflush(stdout);
    if (mode == "crash") {
        std::raise(SIGKILL);
    }
    while (std::getchar() != EOF) {
    }
    std::_Exit(0);
}

class RecoveryTest : public QObject {
    Q_OBJECT
private slots:
    void autosaveWritesTheEditedGraspOnATick();
    void savingOrUndoingToTheFileRemovesTheRecoveryFile();
    void normalCloseRemovesTheFileAndReleasesTheLock();
    void intervalComesFromTheSettings();
    void autosaveFailureIsReportedOnceAndLeavesTheDocument();
    void crashedSessionIsFoundByOrphans();
    void liveSessionsAreNotListed();
    void restoreRecoveredKeepsTheDocumentModified();
    void malformedRecoveryFilesGiveAClearMessage();
    void theWindowRestoresDiscardsOrKeepsOrphans();
};

void RecoveryTest::autosaveWritesTheEditedGraspOnATick()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    GraspDocument doc;
    openPaperExample(doc);
    AutosaveController autosave(&doc, dir.path());
    autosave.setInterval(20ms);
    QSignalSpy written(&autosave, &AutosaveController::autosaved);
    autosave.start();
    QVERIFY(autosave.store().isLocked());
    QVERIFY(QFileInfo::exists(autosave.store().lockPath()));

    QTest::qWait(120); // several ticks: an unmodified document writes nothing
    QCOMPARE(written.count(), 0);
    QVERIFY(!autosave.store().hasRecoveryFile());

    turnJoint(doc, 0.2);
    QVERIFY(doc.isModified());
    QTRY_COMPARE_WITH_TIMEOUT(written.count(), 1, 5000);
    const QString path = autosave.store().recoveryPath();
    QCOMPARE(written.at(0).at(0).toString(), path);
    QCOMPARE(QFileInfo(path).fileName(),
             autosave.store().sessionId().toString(QUuid::WithoutBraces) + QStringLiteral(".recovery.json"));

    const QFile::Permissions others =
        QFileDevice::ReadGroup | QFileDevice::ReadOther | QFileDevice::WriteGroup | QFileDevice::WriteOther;
    QVERIFY(!(QFileInfo(path).permissions() & others)); // the owner's only
    const QJsonObject json = readJson(path);
    QCOMPARE(json.value(QStringLiteral("format")).toString(), QStringLiteral("prehensile-recovery"));
    QCOMPARE(json.value(QStringLiteral("version")).toInt(), 1);
    QCOMPARE(json.value(QStringLiteral("originalPath")).toString(), doc.filePath());
    QCOMPARE(json.value(QStringLiteral("displayName")).toString(), doc.displayName());
    const QDateTime savedAt =
        QDateTime::fromString(json.value(QStringLiteral("savedAt")).toString(), Qt::ISODateWithMs);
    QVERIFY(savedAt.isValid());
    QCOMPARE(savedAt.timeSpec(), Qt::UTC);
    QVERIFY(qAbs(savedAt.secsTo(QDateTime::currentDateTimeUtc())) < 60);
    const std::string project = json.value(QStringLiteral("project")).toString().toStdString();
    QVERIFY(project == serializeProject(doc.grasp()));
    const LoadResult parsed = parseProject(project);
    QVERIFY2(parsed.ok(), parsed.error.message.c_str());
    QVERIFY(*parsed.grasp == doc.grasp());
    QCOMPARE(parsed.grasp->fingers[0].joints[0].initialValue, doc.grasp().fingers[0].joints[0].initialValue);

    QTest::qWait(120); // no change since: no rewrite
    QCOMPARE(written.count(), 1);

    turnJoint(doc, -0.05);
    QTRY_COMPARE_WITH_TIMEOUT(written.count(), 2, 5000);
    const RecoveryStore::Entry entry = RecoveryStore::read(path);
    QVERIFY2(entry.ok(), qPrintable(entry.error));
    QVERIFY(*entry.grasp == doc.grasp());
}

void RecoveryTest::savingOrUndoingToTheFileRemovesTheRecoveryFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = copyOfPaperExample(dir);
    QVERIFY(!file.isEmpty());
    GraspDocument doc;
    QString error;
    QVERIFY2(doc.load(file, &error), qPrintable(error));
    AutosaveController autosave(&doc, dir.filePath(QStringLiteral("recovery")));
    autosave.setInterval(20ms);
    autosave.start();

    turnJoint(doc, 0.3);
    QTRY_VERIFY_WITH_TIMEOUT(autosave.store().hasRecoveryFile(), 5000);
    QVERIFY2(doc.save(file, &error), qPrintable(error));
    QVERIFY(!doc.isModified());
    QVERIFY(!autosave.store().hasRecoveryFile());
    QVERIFY(autosave.store().isLocked()); // the session goes on

    turnJoint(doc, 0.1);
    QTRY_VERIFY_WITH_TIMEOUT(autosave.store().hasRecoveryFile(), 5000);
    doc.undoStack()->undo(); // back to the saved file
    QVERIFY(!doc.isModified());
    QVERIFY(!autosave.store().hasRecoveryFile());
    QTest::qWait(100);
    QVERIFY(!autosave.store().hasRecoveryFile());

    turnJoint(doc, 0.1);
    QVERIFY(autosave.autosaveNow());
    QVERIFY(autosave.store().hasRecoveryFile());
    QVERIFY2(doc.revert(&error), qPrintable(error));
    QVERIFY(!autosave.store().hasRecoveryFile());
}

void RecoveryTest::normalCloseRemovesTheFileAndReleasesTheLock()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QString recoveryFile;
    QString lockFile;
    {
        GraspDocument doc;
        openPaperExample(doc);
        AutosaveController autosave(&doc, dir.path());
        autosave.start();
        turnJoint(doc, 0.2);
        QVERIFY(autosave.autosaveNow());
        recoveryFile = autosave.store().recoveryPath();
        lockFile = autosave.store().lockPath();
        QVERIFY(QFileInfo::exists(recoveryFile));
        QVERIFY(QFileInfo::exists(lockFile));
        QVERIFY(doc.isModified()); // closing without saving is the user's choice
    }
    QVERIFY(!QFileInfo::exists(recoveryFile));
    QVERIFY(!QFileInfo::exists(lockFile));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);

    // An explicit shutdown does the same and stops autosaving.
    GraspDocument doc;
    openPaperExample(doc);
    AutosaveController autosave(&doc, dir.path());
    autosave.setInterval(20ms);
    autosave.start();
    turnJoint(doc, 0.2);
    QTRY_VERIFY_WITH_TIMEOUT(autosave.store().hasRecoveryFile(), 5000);
    autosave.shutdown();
    QVERIFY(!autosave.isRunning());
    QVERIFY(!autosave.store().isLocked());
    turnJoint(doc, 0.1);
    QTest::qWait(100);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);
}

void RecoveryTest::intervalComesFromTheSettings()
{
    QSettings settings;
    settings.remove(AutosaveController::intervalSettingsKey());
    QCOMPARE(milliseconds(AutosaveController::intervalFromSettings()), 60000);
    settings.setValue(AutosaveController::intervalSettingsKey(), 5);
    QCOMPARE(milliseconds(AutosaveController::intervalFromSettings()), 5000);
    GraspDocument doc;
    QTemporaryDir dir;
    {
        AutosaveController autosave(&doc, dir.path());
        QCOMPARE(milliseconds(autosave.interval()), 5000);
        autosave.setInterval(250ms);
        QCOMPARE(milliseconds(autosave.interval()), 250);
    }
    settings.setValue(AutosaveController::intervalSettingsKey(), QStringLiteral("soon"));
    QCOMPARE(milliseconds(AutosaveController::intervalFromSettings()), 60000);
    settings.setValue(AutosaveController::intervalSettingsKey(), 0);
    QCOMPARE(milliseconds(AutosaveController::intervalFromSettings()), 0);
    settings.remove(AutosaveController::intervalSettingsKey());
}

void RecoveryTest::autosaveFailureIsReportedOnceAndLeavesTheDocument()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // A folder below a plain file cannot be created, whoever runs the test.
    const QString blocker = dir.filePath(QStringLiteral("not-a-folder"));
    QVERIFY(writeFile(blocker, "x"));
    const QString folder = blocker + QStringLiteral("/recovery");

    GraspDocument doc;
    openPaperExample(doc);
    AutosaveController autosave(&doc, folder);
    QSignalSpy failures(&autosave, &AutosaveController::failed);
    autosave.setInterval(20ms);
    autosave.start();
    QCOMPARE(failures.count(), 0); // nothing at risk yet
    turnJoint(doc, 0.2);
    const Grasp edited = doc.grasp();
    QTRY_COMPARE_WITH_TIMEOUT(failures.count(), 1, 5000);
    QTest::qWait(200); // many more ticks, each one failing
    QCOMPARE(failures.count(), 1);
    const QString message = failures.at(0).at(0).toString();
    QVERIFY2(message.startsWith(QStringLiteral("Autosave failed: ") + folder), qPrintable(message));
    QVERIFY(doc.isModified());
    QVERIFY(doc.grasp() == edited);
    QVERIFY(!QFileInfo(folder).exists());
    QVERIFY(!autosave.autosaveNow());
    QCOMPARE(failures.count(), 1);

    // Once the folder can be written again, autosaving resumes; a later failure is reported anew.
    QVERIFY(QFile::remove(blocker));
    QTRY_VERIFY_WITH_TIMEOUT(autosave.store().hasRecoveryFile(), 5000);
    QCOMPARE(failures.count(), 1);
    const RecoveryStore::Entry entry = RecoveryStore::read(autosave.store().recoveryPath());
    QVERIFY2(entry.ok(), qPrintable(entry.error));
    QVERIFY(*entry.grasp == edited);
}

void RecoveryTest::crashedSessionIsFoundByOrphans()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QProcess child;
    startChild(child, "crash", dir.path());
    QVERIFY2(child.waitForFinished(60000), qPrintable(child.errorString()));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    const QString recoveryFile = QString::fromLocal8Bit(child.readAllStandardOutput()).trimmed();
    QVERIFY2(QFileInfo::exists(recoveryFile), qPrintable(recoveryFile + child.readAllStandardError()));
    const QString lockFile = recoveryFile.chopped(QStringLiteral(".recovery.json").size()) + QStringLiteral(".lock");
    QVERIFY(QFileInfo::exists(lockFile)); // the dead session's lock stayed behind

    GraspDocument expected;
    openPaperExample(expected);
    turnJoint(expected, childEdit);

    RecoveryStore store(dir.path());
    std::vector<RecoveryStore::Entry> orphans = store.orphans();
    QCOMPARE(orphans.size(), std::size_t{1});
    const RecoveryStore::Entry& entry = orphans[0];
    QCOMPARE(entry.path, QFileInfo(recoveryFile).absoluteFilePath());
    QVERIFY2(entry.ok(), qPrintable(entry.error));
    QVERIFY(entry.error.isEmpty());
    QVERIFY(*entry.grasp == expected.grasp());
    QCOMPARE(entry.originalPath, expected.filePath());
    QCOMPARE(entry.displayName, expected.displayName());
    QVERIFY(entry.savedAt.isValid());
    QVERIFY(qAbs(entry.savedAt.secsTo(QDateTime::currentDateTimeUtc())) < 120);
    QVERIFY(store.isClaimed(entry));
    QVERIFY(QFileInfo::exists(lockFile)); // now held by this store

    // Claimed by a live store: another one does not offer it too.
    RecoveryStore other(dir.path());
    QCOMPARE(other.orphans().size(), std::size_t{0});
    QString error;
    QVERIFY(!other.discard(entry, &error));
    QVERIFY2(error.contains(entry.path), qPrintable(error));
    QVERIFY(QFileInfo::exists(recoveryFile));

    store.release(entry); // keep for later
    QVERIFY(!QFileInfo::exists(lockFile));
    QVERIFY(QFileInfo::exists(recoveryFile));
    orphans = other.orphans();
    QCOMPARE(orphans.size(), std::size_t{1});
    QVERIFY(other.discard(orphans[0], &error));
    QVERIFY(!QFileInfo::exists(recoveryFile));
    QVERIFY(!QFileInfo::exists(lockFile));
    QCOMPARE(other.orphans().size(), std::size_t{0});
}

void RecoveryTest::liveSessionsAreNotListed()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());

    // Another store of this process.
    RecoveryStore live(dir.path());
    QVERIFY(live.write(ExampleGrasps::paperExample(), {}, QStringLiteral("live")));
    const QByteArray liveBytes = readAll(live.recoveryPath());
    RecoveryStore store(dir.path());
    QCOMPARE(store.orphans().size(), std::size_t{0});
    QString error;
    QVERIFY(!store.discard(RecoveryStore::read(live.recoveryPath()), &error));
    QVERIFY2(error.contains(QStringLiteral("in use")), qPrintable(error));
    QCOMPARE(readAll(live.recoveryPath()), liveBytes);
    QVERIFY(QFileInfo::exists(live.lockPath()));

    // Another process, alive while we look, then killed.
    QProcess child;
    startChild(child, "hold", dir.path());
    QVERIFY2(child.waitForStarted(30000), qPrintable(child.errorString()));
    const QString childFile = readChildLine(child);
    QVERIFY2(QFileInfo::exists(childFile), qPrintable(childFile + child.readAllStandardError()));
    const QByteArray childBytes = readAll(childFile);
    QCOMPARE(store.orphans().size(), std::size_t{0});
    QCOMPARE(readAll(childFile), childBytes);
    QCOMPARE(child.state(), QProcess::Running);

    child.kill();
    QVERIFY(child.waitForFinished(30000));
    const std::vector<RecoveryStore::Entry> orphans = store.orphans();
    QCOMPARE(orphans.size(), std::size_t{1});
    QCOMPARE(orphans[0].path, QFileInfo(childFile).absoluteFilePath());
    QVERIFY2(orphans[0].ok(), qPrintable(orphans[0].error));
    GraspDocument expected;
    openPaperExample(expected);
    turnJoint(expected, childEdit);
    QVERIFY(*orphans[0].grasp == expected.grasp());
    QCOMPARE(readAll(live.recoveryPath()), liveBytes); // still untouched
}

void RecoveryTest::restoreRecoveredKeepsTheDocumentModified()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = copyOfPaperExample(dir);
    QVERIFY(!file.isEmpty());
    Grasp recovered = ExampleGrasps::paperExample();
    recovered.fingers[1].joints[0].initialValue += 0.05;

    GraspDocument doc;
    QSignalSpy modified(&doc, &GraspDocument::modifiedChanged);
    doc.restoreRecovered(recovered, file);
    QVERIFY(doc.grasp() == recovered);
    QCOMPARE(doc.filePath(), file);
    QVERIFY(doc.isModified());
    QCOMPARE(modified.last().at(0).toBool(), true);
    QVERIFY(!doc.undoStack()->canUndo());

    QString error;
    QVERIFY2(doc.save(doc.filePath(), &error), qPrintable(error));
    QVERIFY(!doc.isModified());
    GraspDocument reopened;
    QVERIFY2(reopened.load(file, &error), qPrintable(error));
    QVERIFY(reopened.grasp() == recovered);
}

void RecoveryTest::theWindowRestoresDiscardsOrKeepsOrphans()
{
    // One window for the whole story (see MainWindow's tests: one per process).
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = copyOfPaperExample(dir);
    QVERIFY(!file.isEmpty());
    const QByteArray fileBefore = readAll(file);
    const QString folder = dir.filePath(QStringLiteral("recovery"));
    Grasp recovered;
    {
        GraspDocument doc;
        QString error;
        QVERIFY2(doc.load(file, &error), qPrintable(error));
        recovered = doc.grasp();
    }
    recovered.fingers[0].joints[1].initialValue -= 0.075;
    recovered.fingers[1].name = "recovered thumb";
    Grasp untitled = ExampleGrasps::paperExample();
    untitled.fingers[0].joints[0].initialValue += 0.3;
    const QString mine = leaveOrphan(folder, recovered, file, QStringLiteral("mine.grasp.json"));
    const QString other = leaveOrphan(folder, untitled, {}, QStringLiteral("Untitled"));
    const QString damaged = QDir(folder).filePath(QStringLiteral("damaged.recovery.json"));
    QVERIFY(writeFile(damaged, "{\"format\": \"prehensile-recovery\", \"version\": 1, \"project\": \"{\"}"));
    auto lockOf = [](const QString& path) {
        return path.chopped(QStringLiteral(".recovery.json").size()) + QStringLiteral(".lock");
    };
    for (const QString& path : {mine, other, damaged}) {
        QVERIFY(QFileInfo::exists(path));
        QVERIFY(!QFileInfo::exists(lockOf(path)));
    }

    MainWindow window;
    window.files()->setInteractive(false);
    window.setRecoveryFolder(folder);
    std::map<QString, AutosaveController::Choice> answers = {
        {QStringLiteral("mine.grasp.json"), AutosaveController::Choice::Restore},
        {QStringLiteral("Untitled"), AutosaveController::Choice::KeepForLater},
        {QStringLiteral("damaged.recovery.json"), AutosaveController::Choice::Restore}};
    QStringList asked;
    QStringList messages;
    bool untitledOffered = false;
    window.setRecoveryChooser([&](const RecoveryStore::Entry& e) {
        const QString key = e.ok() ? e.displayName : QFileInfo(e.path).fileName();
        asked << key;
        messages << e.error;
        if (key == QStringLiteral("Untitled")) {
            untitledOffered = e.ok() && *e.grasp == untitled && e.originalPath.isEmpty();
        }
        return answers.at(key);
    });
    QVERIFY(window.recoverUnsavedWork() == 0); // not before startRecovery()
    QVERIFY(asked.isEmpty());
    window.startRecovery(true);

    // Each orphan was asked about once.
    QCOMPARE(asked.size(), 3);
    QVERIFY(asked.contains(QStringLiteral("mine.grasp.json")));
    QVERIFY(asked.contains(QStringLiteral("Untitled")));
    QVERIFY(asked.contains(QStringLiteral("damaged.recovery.json")));
    QVERIFY(untitledOffered);
    const QString damagedMessage = messages.at(asked.indexOf(QStringLiteral("damaged.recovery.json")));
    QVERIFY2(damagedMessage.startsWith(QFileInfo(damaged).absoluteFilePath() + QStringLiteral(": ")),
             qPrintable(damagedMessage));

    // Restore: the recovered grasp, modified, with its original path; the project is untouched.
    GraspDocument& doc = *window.document();
    QVERIFY(doc.grasp() == recovered);
    QCOMPARE(doc.filePath(), file);
    QVERIFY(doc.isModified());
    QVERIFY(window.isWindowModified());
    QCOMPARE(readAll(file), fileBefore);
    // The orphan's entry is gone; the window's own session holds the work now.
    QVERIFY(!QFileInfo::exists(mine));
    QVERIFY(!QFileInfo::exists(lockOf(mine)));
    const QString own = window.autosave()->store().recoveryPath();
    const RecoveryStore::Entry ownEntry = RecoveryStore::read(own);
    QVERIFY2(ownEntry.ok(), qPrintable(ownEntry.error));
    QVERIFY(*ownEntry.grasp == recovered);
    QCOMPARE(ownEntry.originalPath, file);
    // Keep for later, and the damaged one asked to be restored: both stay, unclaimed.
    for (const QString& path : {other, damaged}) {
        QVERIFY2(QFileInfo::exists(path), qPrintable(path));
        QVERIFY2(!QFileInfo::exists(lockOf(path)), qPrintable(path));
    }
    QCOMPARE(window.statusBar()->currentMessage(), damagedMessage);

    // File > Recover Unsaved Work: discard what is left.
    answers[QStringLiteral("Untitled")] = AutosaveController::Choice::Discard;
    answers[QStringLiteral("damaged.recovery.json")] = AutosaveController::Choice::Discard;
    QCOMPARE(window.recoverUnsavedWork(), 0);
    QCOMPARE(asked.size(), 5);
    for (const QString& path : {other, damaged}) {
        QVERIFY2(!QFileInfo::exists(path), qPrintable(path));
        QVERIFY2(!QFileInfo::exists(lockOf(path)), qPrintable(path));
    }
    QVERIFY(doc.grasp() == recovered); // discarding others leaves the document alone
    QVERIFY(QFileInfo::exists(own));   // and the session's own entry
    QCOMPARE(window.recoverUnsavedWork(), 0);
    QCOMPARE(asked.size(), 5);
    QCOMPARE(window.statusBar()->currentMessage(), QStringLiteral("No unsaved work to recover"));

    // Save writes the original file and ends the need for recovery.
    QVERIFY(window.files()->save());
    QVERIFY(!doc.isModified());
    QVERIFY(!QFileInfo::exists(own));
    {
        GraspDocument reopened;
        QString error;
        QVERIFY2(reopened.load(file, &error), qPrintable(error));
        QVERIFY(reopened.grasp() == recovered);
    }

    // An autosave failure shows in the status bar, once.
    AutosaveController* autosave = window.autosave();
    QSignalSpy failures(autosave, &AutosaveController::failed);
    QVERIFY(QDir().mkpath(own)); // a folder where the recovery file goes
    turnJoint(doc, 0.1);
    QVERIFY(!autosave->autosaveNow());
    QVERIFY(!autosave->autosaveNow());
    QCOMPARE(failures.count(), 1);
    const QString shown = window.statusBar()->currentMessage();
    QVERIFY2(
        shown.startsWith(QStringLiteral("Autosave failed: cannot write ") + own + QStringLiteral(": it is a folder")),
        qPrintable(shown));
    QVERIFY(doc.isModified());
    QVERIFY(QDir(own).removeRecursively());
    QVERIFY(autosave->autosaveNow());
    QVERIFY(QFileInfo::exists(own));

    // Closing the window (after the unsaved-changes question) is a normal close.
    QVERIFY(window.close());
    QVERIFY(!QFileInfo::exists(own));
    QCOMPARE(QDir(folder).entryList(QDir::Files | QDir::Hidden).size(), 0);
}

void RecoveryTest::malformedRecoveryFilesGiveAClearMessage()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString folder = dir.filePath(QStringLiteral("recovery"));
    QVERIFY(QDir().mkpath(folder));
    auto recoveryJson = [](const QJsonValue& project, int version = 1) {
        QJsonObject o;
        o.insert(QStringLiteral("format"), QStringLiteral("prehensile-recovery"));
        o.insert(QStringLiteral("version"), version);
        o.insert(QStringLiteral("originalPath"), QStringLiteral("/nowhere/bad.grasp.json"));
        o.insert(QStringLiteral("savedAt"), QStringLiteral("2025-03-04T05:06:07.089Z"));
        o.insert(QStringLiteral("displayName"), QStringLiteral("bad.grasp.json"));
        o.insert(QStringLiteral("project"), project);
        return QJsonDocument(o).toJson();
    };
    std::string badStiffness = serializeProject(ExampleGrasps::paperExample());
    const std::size_t at = badStiffness.find("\"stiffness\": ");
    QVERIFY(at != std::string::npos);
    badStiffness.insert(at + 13, "-");
    struct Case {
        const char* name;
        QByteArray bytes;
        QString expected;
    };
    const std::vector<Case> cases = {
        {"truncated", QByteArray("{\"format\": \"prehensile-recovery\", \"vers"), QStringLiteral("not valid JSON")},
        {"array", QByteArray("[1, 2]"), QStringLiteral("expected a JSON object")},
        {"other-format", QByteArray("{\"format\": \"something-else\"}"), QStringLiteral("not a Prehensile recovery")},
        {"newer", recoveryJson(QStringLiteral("{}"), 2), QStringLiteral("version 2 is newer")},
        {"no-project", recoveryJson(QJsonValue(42)), QStringLiteral("\"project\": expected the project text")},
        {"bad-project", recoveryJson(QString::fromStdString(badStiffness)),
         QStringLiteral("the autosaved project cannot be read: fingers[")},
        {"empty", QByteArray(), QStringLiteral("not valid JSON")},
    };
    QStringList paths;
    for (const Case& c : cases) {
        const QString path = QDir(folder).filePath(QString::fromLatin1(c.name) + QStringLiteral(".recovery.json"));
        QVERIFY(writeFile(path, c.bytes));
        paths << QFileInfo(path).absoluteFilePath();
        const RecoveryStore::Entry entry = RecoveryStore::read(path);
        QVERIFY2(!entry.ok(), c.name);
        QVERIFY2(entry.error.startsWith(paths.last() + QStringLiteral(": ")), qPrintable(entry.error));
        QVERIFY2(entry.error.contains(c.expected), qPrintable(entry.error));
    }
    const RecoveryStore::Entry named = RecoveryStore::read(paths[5]);
    QCOMPARE(named.displayName, QStringLiteral("bad.grasp.json"));
    QCOMPARE(named.originalPath, QStringLiteral("/nowhere/bad.grasp.json"));
    QCOMPARE(named.savedAt, QDateTime(QDate(2025, 3, 4), QTime(5, 6, 7, 89), Qt::UTC));
    QVERIFY2(named.error.contains(QStringLiteral("stiffness")), qPrintable(named.error));
    QVERIFY(!RecoveryStore::read(dir.filePath(QStringLiteral("missing.recovery.json"))).error.isEmpty());

    // Listed as orphans with their messages; asking to restore one keeps it and the document.
    GraspDocument doc;
    openPaperExample(doc);
    const Grasp before = doc.grasp();
    AutosaveController autosave(&doc, folder);
    autosave.start();
    QStringList offered;
    const AutosaveController::Outcome kept = autosave.recover([&offered](const RecoveryStore::Entry& e) {
        offered << e.error;
        return AutosaveController::Choice::Restore;
    });
    QCOMPARE(offered.size(), static_cast<qsizetype>(cases.size()));
    QCOMPARE(kept.restored, 0);
    QCOMPARE(kept.kept, static_cast<int>(cases.size()));
    QCOMPARE(kept.errors.size(), static_cast<qsizetype>(cases.size()));
    for (const QString& e : kept.errors) {
        QVERIFY2(e.startsWith(folder + QLatin1Char('/')) && e.contains(QStringLiteral(".recovery.json: ")),
                 qPrintable(e));
    }
    QVERIFY(doc.grasp() == before);
    QVERIFY(!doc.isModified());
    for (const QString& path : paths) {
        QVERIFY2(QFileInfo::exists(path), qPrintable(path)); // not deleted unasked
    }

    // Discarding them is the user's call, and it works.
    const AutosaveController::Outcome discarded =
        autosave.recover([](const RecoveryStore::Entry&) { return AutosaveController::Choice::Discard; });
    QCOMPARE(discarded.discarded, static_cast<int>(cases.size()));
    for (const QString& path : paths) {
        QVERIFY2(!QFileInfo::exists(path), qPrintable(path));
    }
    QCOMPARE(autosave.store().orphans().size(), std::size_t{0});
}

int main(int argc, char** argv)
{
    const QByteArray childMode = qgetenv(childModeVariable);
    if (!childMode.isEmpty()) {
        return runChildSession(argc, argv, childMode);
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("PrehensileTests"));
    QApplication::setApplicationName(QStringLiteral("RecoveryTest"));
    RecoveryTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "RecoveryTest.moc"
