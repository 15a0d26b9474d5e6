// prehensile: the interactive grasp editor.
//
//   prehensile [FILE]                      open FILE (the paper example when none is given)
//   prehensile --screenshot OUT.png FILE   render the window with FILE loaded to OUT.png and exit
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
                 "       prehensile --screenshot OUT.png [FILE]\n";
}

} // namespace

int main(int argc, char* argv[])
{
    QString screenshot;
    QString file;
    bool headless = false;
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

    if (!screenshot.isEmpty()) {
        window.setDarkTheme(false);
        window.resize(1440, 900);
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
    window.show();
    return QApplication::exec();
}
