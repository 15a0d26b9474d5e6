// prehensile: the interactive grasp editor.
//
//   prehensile [FILE]                      open FILE (the paper example when none is given)
//   prehensile --screenshot OUT.png FILE   render the window with FILE loaded to OUT.png and exit
//   --dark                                 use the dark palette
//
// With no display (no DISPLAY / WAYLAND_DISPLAY and no QT_QPA_PLATFORM) it says so, writes
// prehensile-screenshot.png and prints the analysis as text instead of failing.
#include "canvas/GraspCanvas.h"
#include "document/GraspDocument.h"
#include "io/AnalysisJson.h"
#include "window/FileController.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QIcon>
#include <QRegularExpression>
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

/// "object", "fingers[1]", "fingers[1].joints[0]", "fingers[1].joints[0].contacts[0]" or
/// "fingers[1].contacts[0]" (a palm contact) as a selection.
prehensile::widgets::GraspRef parseRef(const QString& path)
{
    using prehensile::widgets::GraspRef;
    if (path == QStringLiteral("object")) {
        return GraspRef::object();
    }
    static const QRegularExpression re(
        QStringLiteral(R"(^fingers\[(\d+)\](?:\.joints\[(\d+)\])?(?:\.contacts\[(\d+)\])?$)"));
    const QRegularExpressionMatch m = re.match(path);
    if (!m.hasMatch()) {
        return {};
    }
    const int f = m.captured(1).toInt();
    const int j = m.captured(2).isEmpty() ? -1 : m.captured(2).toInt();
    if (!m.captured(3).isEmpty()) {
        return GraspRef::contactRef(f, j, m.captured(3).toInt());
    }
    return j >= 0 ? GraspRef::jointRef(f, j) : GraspRef::fingerRef(f);
}

void usage()
{
    std::cout << "usage: prehensile [FILE]\n"
                 "       prehensile --screenshot OUT.png [FILE]\n"
                 "options: --dark (dark palette), --select PATH (e.g. fingers[0].joints[1].contacts[0]), --version\n";
}

} // namespace

int main(int argc, char* argv[])
{
    QString screenshot;
    QString file;
    bool headless = false;
    bool dark = false;
    QString select;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            usage();
            return 0;
        }
        if (arg == "--version") {
            std::cout << "prehensile " << PREHENSILE_VERSION << "\n";
            return 0;
        }
        if (arg == "--select" && i + 1 < argc) {
            select = QString::fromLocal8Bit(argv[++i]);
            continue;
        }
        if (arg == "--dark") {
            dark = true;
            continue;
        }
        if (arg == "--screenshot") {
            if (i + 1 >= argc) {
                usage();
                return 2;
            }
            screenshot = QString::fromLocal8Bit(argv[++i]);
        } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
            // Qt's own options (-platform, -style, ...) are left to QApplication.
            continue;
        } else if (file.isEmpty()) {
            file = QString::fromLocal8Bit(argv[i]);
        }
    }
    if (!hasDisplay()) {
        headless = true;
        qputenv("QT_QPA_PLATFORM", "offscreen");
        if (screenshot.isEmpty()) {
            screenshot = QStringLiteral("prehensile-screenshot.png");
        }
    }

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Prehensile"));
    QApplication::setApplicationName(QStringLiteral("Prehensile"));
    QApplication::setApplicationVersion(QStringLiteral(PREHENSILE_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/prehensile.svg")));

    prehensile::widgets::MainWindow window;
    if (!screenshot.isEmpty()) {
        window.files()->setInteractive(false);
    }
    if (file.isEmpty()) {
        window.openPaperExample();
    } else if (!window.files()->openFile(file)) {
        std::cerr << "prehensile: " << window.files()->lastError().toStdString() << "\n";
        if (!screenshot.isEmpty()) {
            return 2;
        }
    }

    if (!select.isEmpty()) {
        window.document()->setSelection(parseRef(select));
    }
    if (!screenshot.isEmpty()) {
        window.setDarkTheme(dark);
        window.resize(1680, 1050);
        window.show();
        window.canvas()->fitToView();
        QApplication::processEvents();
        if (!window.saveScreenshot(screenshot)) {
            std::cerr << "prehensile: cannot write " << screenshot.toStdString() << "\n";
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
    if (dark) {
        window.setDarkTheme(true);
    }
    window.show();
    return QApplication::exec();
}
