// yalta-studio: the desktop editor and monitor (cli.md §4).

#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/studio_options.h"

#include <QApplication>
#include <QFile>
#include <QIcon>
#include <QMessageBox>
#include <QTimer>
#include <iostream>
#include <string>
#include <vector>

namespace {

// Whether Qt's default platform plugin can reach a display. Only meaningful on X11 and
// Wayland systems; elsewhere the platform always has one.
bool hasDisplay() {
#if defined(Q_OS_UNIX) && !defined(Q_OS_MACOS)
    return !qEnvironmentVariableIsEmpty("DISPLAY")
           || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
#else
    return true;
#endif
}

} // namespace

int main(int argc, char **argv) {
    using namespace yalta::studio;

    // Everything that can be answered without a window is answered before QApplication
    // exists: it aborts when there is no display (DESIGN.md §4).
    const yalta::Result<StudioOptions> parsed =
        parseStudioOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (!parsed.ok()) {
        std::cerr << "yalta-studio: " << parsed.error() << '\n' << studioUsage() << '\n';
        return 2;
    }
    const StudioOptions &options = parsed.value();
    if (options.help) {
        std::cout << studioHelp();
        return 0;
    }
    if (options.version) {
        std::cout << "yalta-studio " YALTA_VERSION "\n";
        return 0;
    }
    if (options.run || !options.world.empty() || !options.script.empty())
        std::cerr << "yalta-studio: note: Run mode arrives with the monitor; --run, --world "
                     "and --script are accepted but the editor opens instead\n";

    const bool screenshot = !options.screenshot.empty();
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && !hasDisplay()) {
        if (!screenshot) {
            std::cerr << "yalta-studio: no display (set DISPLAY, or QT_QPA_PLATFORM=offscreen)\n";
            return 1;
        }
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }

    int qtArgc = 1; // Qt sees the program name only: every argument was ours
    QApplication app(qtArgc, argv);
    QApplication::setOrganizationName(QStringLiteral("YALTA"));
    QApplication::setApplicationName(QStringLiteral("yalta-studio"));
    QApplication::setApplicationVersion(QStringLiteral(YALTA_VERSION));
    QApplication::setStyle(QStringLiteral("Fusion"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/yalta-studio.svg")));

    MainWindow window;
    const QString file = QFile::decodeName(options.file.c_str());
    const yalta::Status opened = file.isEmpty() ? yalta::succeeded() : window.openFile(file);

    if (screenshot) {
        if (!opened.ok()) {
            std::cerr << "yalta-studio: " << opened.error() << '\n';
            return 1;
        }
        window.show();
        // Queued, so that the layout requests posted by show() are handled first.
        QTimer::singleShot(0, &window, [&window, &options] {
            const yalta::Status saved =
                saveScreenshot(window, QFile::decodeName(options.screenshot.c_str()));
            if (!saved.ok())
                std::cerr << "yalta-studio: " << saved.error() << '\n';
            QApplication::exit(saved.ok() ? 0 : 1);
        });
        return QApplication::exec();
    }

    window.readSettings();
    window.show();
    if (!opened.ok())
        QMessageBox::warning(&window, QObject::tr("Open plan"),
                             QString::fromStdString(opened.error()));
    return QApplication::exec();
}
