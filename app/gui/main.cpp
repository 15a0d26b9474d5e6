// prehensile: the interactive grasp editor.
//
//   prehensile [FILE]                      open FILE (the paper example when none is given)
//   prehensile --screenshot OUT.png FILE   render the window with FILE loaded to OUT.png and exit
//   prehensile --headless --script SCRIPT [--output-dir DIR] [FILE]
//                                          run an edit script on FILE (or on the script's
//                                          "project") without a display
//                                          (docs/headless.md); exit 0 when every expectation
//                                          held, 1 when one failed, 2 on a bad script or file
//   --dark                                 use the dark palette
//
// With no display (no DISPLAY / WAYLAND_DISPLAY and no QT_QPA_PLATFORM) it says so, writes
// prehensile-screenshot.png and prints the analysis as text instead of failing.
#include "canvas/GraspCanvas.h"
#include "document/GraspDocument.h"
#include "document/GraspRefPath.h"
#include "io/AnalysisJson.h"
#include "panels/plots/FullMarginRunner.h"
#include "script/EditScript.h"
#include "script/ScriptRunner.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QIcon>
#include <QThread>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace {

bool hasDisplay()
{
#if defined(Q_OS_LINUX)
    return std::getenv("QT_QPA_PLATFORM") != nullptr || std::getenv("DISPLAY") != nullptr ||
           std::getenv("WAYLAND_DISPLAY") != nullptr;
#else
    return true;
#endif
}

void usage()
{
    std::cout << "usage: prehensile [FILE]\n"
                 "       prehensile --screenshot OUT.png [FILE]\n"
                 "       prehensile --headless --script SCRIPT [--output-dir DIR] [FILE]\n"
                 "options: --dark (dark palette), --select PATH (e.g. fingers[0].joints[1].contacts[0]), --version\n"
                 "The script mode writes STEM.grasp.json, STEM.analysis.json and STEM.png to DIR (default: the\n"
                 "current folder), STEM being the script's name without .script.json; it exits 0 when every\n"
                 "expectation held, 1 when one failed and 2 when the script or the file cannot be used.\n";
}

/// The script's name without its folder and without ".script.json" (or ".json").
QString scriptStem(const QString& path)
{
    QString name = QFileInfo(path).fileName();
    for (const QString& suffix : {QStringLiteral(".script.json"), QStringLiteral(".json")}) {
        if (name.endsWith(suffix) && name.size() > suffix.size()) {
            name.chop(suffix.size());
            break;
        }
    }
    return name;
}

/// Reads and parses an edit script; prints why not and returns nothing when it cannot.
std::optional<prehensile::widgets::EditScript> readScript(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        std::cerr << "prehensile: cannot read the script " << path.toStdString() << ": "
                  << f.errorString().toStdString() << "\n";
        return std::nullopt;
    }
    const QByteArray bytes = f.read(static_cast<qint64>(prehensile::widgets::maxEditScriptBytes) + 1);
    const prehensile::widgets::EditScriptParse parsed =
        prehensile::widgets::parseEditScript(std::string(bytes.constData(), static_cast<std::size_t>(bytes.size())));
    if (!parsed.script) {
        std::cerr << "prehensile: " << path.toStdString() << ": " << parsed.error << "\n";
        return std::nullopt;
    }
    return parsed.script;
}

/// In the script mode the report is the output: the offscreen platform's notes on what it
/// cannot do (window hints, raising) are dropped; everything else goes to stderr as usual.
void scriptMessages(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (type <= QtWarningMsg && (message.startsWith(QLatin1String("This plugin does not support")) ||
                                 message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))) {
        return;
    }
    std::cerr << qPrintable(qFormatLogMessage(type, context, message)) << "\n";
}

/// Whether argv asks for an option, before QApplication exists: the platform must be chosen
/// first, and only these two options decide it.
bool argvHas(int argc, char* argv[], const char* option)
{
    const std::string name(option);
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == name || arg.rfind(name + "=", 0) == 0) {
            return true;
        }
    }
    return false;
}

/// --screenshot: the window with its file, the full load margin computed (up to 5 s), written to
/// `screenshot`; without a display, the analysis as text too. The exit status.
int writeScreenshot(prehensile::widgets::MainWindow& window, const QString& screenshot, bool dark, bool headless)
{
    window.setDarkTheme(dark);
    window.resize(1680, 1050);
    window.show();
    window.canvas()->fitToView();
    QApplication::processEvents();
    // The full model's load margin comes from a worker thread: picture it, not "computing".
    const auto* margin = prehensile::widgets::FullMarginRunner::of(window.document());
    QElapsedTimer waited;
    waited.start();
    while (margin->state() == prehensile::widgets::FullMarginRunner::State::Computing && waited.elapsed() < 5000) {
        QApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(5);
    }
    QApplication::processEvents();
    if (QString why; !window.saveScreenshot(screenshot, &why)) {
        std::cerr << "prehensile: " << why.toStdString() << "\n";
        return 1;
    }
    if (headless) {
        std::cout << "prehensile: no display; wrote the window to " << screenshot.toStdString() << "\n\n";
        prehensile::widgets::GraspDocument* doc = window.document();
        std::cout << prehensile::analysisToText(doc->analysis(), doc->grasp());
    } else {
        std::cout << "wrote " << screenshot.toStdString() << "\n";
    }
    return 0;
}

} // namespace

int main(int argc, char* argv[])
{
    const bool scriptMode = argvHas(argc, argv, "--headless");
    bool headless = false;
    if (scriptMode) {
        qInstallMessageHandler(scriptMessages);
        if (std::getenv("QT_QPA_PLATFORM") == nullptr) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        }
    } else if (!hasDisplay()) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        headless = !argvHas(argc, argv, "--help") && !argvHas(argc, argv, "--version");
    }

    // QApplication takes its own options (-platform NAME, -style NAME, ...) out of argv first;
    // QCommandLineParser then reads what is left, so "-platform offscreen FILE" opens FILE.
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Prehensile"));
    QApplication::setApplicationName(QStringLiteral("Prehensile"));
    QApplication::setApplicationVersion(QStringLiteral(PREHENSILE_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/prehensile.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Prehensile: stability of planar enveloping grasps."));
    const QCommandLineOption helpOption = parser.addHelpOption();
    const QCommandLineOption versionOption = parser.addVersionOption();
    const QCommandLineOption screenshotOption(QStringLiteral("screenshot"),
                                              QStringLiteral("Render the window with FILE loaded to OUT.png and exit."),
                                              QStringLiteral("OUT.png"));
    const QCommandLineOption headlessOption(QStringLiteral("headless"),
                                            QStringLiteral("Run an edit script without a display (with --script)."));
    const QCommandLineOption scriptOption(QStringLiteral("script"),
                                          QStringLiteral("The edit script to run (docs/headless.md)."),
                                          QStringLiteral("SCRIPT"));
    const QCommandLineOption outputDirOption(QStringLiteral("output-dir"),
                                             QStringLiteral("Where the script mode writes its outputs (default: .)."),
                                             QStringLiteral("DIR"), QStringLiteral("."));
    const QCommandLineOption darkOption(QStringLiteral("dark"), QStringLiteral("Use the dark palette."));
    const QCommandLineOption selectOption(QStringLiteral("select"),
                                          QStringLiteral("Select a part, e.g. fingers[0].joints[1].contacts[0]."),
                                          QStringLiteral("PATH"));
    parser.addOptions({screenshotOption, headlessOption, scriptOption, outputDirOption, darkOption, selectOption});
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("The project to open (the paper example when none is given)."));
    if (!parser.parse(QApplication::arguments())) {
        std::cerr << "prehensile: " << parser.errorText().toStdString() << "\n";
        usage();
        return 2;
    }
    if (parser.isSet(helpOption)) {
        usage();
        std::cout << "\n" << parser.helpText().toStdString();
        return 0;
    }
    if (parser.isSet(versionOption)) {
        std::cout << "prehensile " << PREHENSILE_VERSION << "\n";
        return 0;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        std::cerr << "prehensile: one project at a time, got " << positional.size() << " files\n";
        return 2;
    }
    QString file = positional.isEmpty() ? QString() : positional.front();
    QString screenshot = parser.value(screenshotOption);
    const QString script = parser.value(scriptOption);
    const QString outputDir = parser.value(outputDirOption);
    const bool dark = parser.isSet(darkOption);
    const QString select = parser.value(selectOption);
    if (scriptMode != !script.isEmpty()) {
        std::cerr << "prehensile: --headless and --script go together\n";
        usage();
        return 2;
    }
    if (headless && screenshot.isEmpty()) {
        screenshot = QStringLiteral("prehensile-screenshot.png");
    }

    std::optional<prehensile::widgets::EditScript> parsedScript;
    if (scriptMode) {
        parsedScript = readScript(script);
        if (!parsedScript) {
            return 2;
        }
    }

    if (scriptMode && file.isEmpty() && !parsedScript->project.empty()) {
        file = QDir::cleanPath(QFileInfo(script).dir().filePath(QString::fromStdString(parsedScript->project)));
    }

    prehensile::widgets::MainWindow window;
    if (!screenshot.isEmpty() || scriptMode) {
        window.files()->setInteractive(false);
    }
    if (file.isEmpty()) {
        window.openPaperExample();
    } else if (!window.files()->openFile(file)) {
        std::cerr << "prehensile: " << window.files()->lastError().toStdString() << "\n";
        if (!screenshot.isEmpty() || scriptMode) {
            return 2;
        }
    }

    if (!select.isEmpty()) {
        window.document()->setSelection(prehensile::widgets::parseRefPath(select.toStdString()));
    }
    if (scriptMode) {
        window.setDarkTheme(dark);
        // A script says what it wants: the user's remembered setting does not carry into it.
        window.document()->setKeepFingersClosed(false);
        window.resize(1680, 1050);
        window.show();
        window.canvas()->fitToView();
        QApplication::processEvents();
        prehensile::widgets::ScriptRunner runner(&window, outputDir, std::cout);
        return runner.run(*parsedScript, scriptStem(script));
    }
    if (!screenshot.isEmpty()) {
        return writeScreenshot(window, screenshot, dark, headless);
    }
    if (dark) {
        window.setDarkTheme(true);
    }
    window.show();
    window.startRecovery(true);
    return QApplication::exec();
}
