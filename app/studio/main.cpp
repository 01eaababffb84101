// yalta-studio: the desktop editor and monitor (cli.md §4).

#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/studio_options.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/replay_mode.h"
#include "monitor/replay_session.h"
#include "monitor/run_mode.h"
#include "monitor/run_session.h"
#include "util/allocator_policy.h"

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
    yalta::keepFreedMemoryForReuse();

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
    if (!options.run && (!options.world.empty() || !options.script.empty()))
        std::cerr << "yalta-studio: note: --world and --script choose Run mode's environment; "
                     "without --run the editor opens\n";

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
    if (screenshot)
        window.setRecoveryPrompt({}); // nobody to ask: an autosave copy waits for next time
    const QString file = QFile::decodeName(options.file.c_str());
    const yalta::Status opened = file.isEmpty() ? yalta::succeeded() : window.openFile(file);

    yalta::Status running = yalta::succeeded();
    if (opened.ok() && options.run)
        running = window.startRun(options.world, options.script);
    else if (opened.ok() && !options.replay.empty())
        running = window.startReplay(QFile::decodeName(options.replay.c_str()));

    if (screenshot) {
        for (const yalta::Status &status : {opened, running}) {
            if (!status.ok()) {
                std::cerr << "yalta-studio: " << status.error() << '\n';
                return 1;
            }
        }
        window.show();
        // cli.md §4: with --run, the picture shows the run's end, reached as fast as possible.
        if (yalta::monitor::RunMode *run = window.runMode())
            run->session()->clock().runToEnd();
        if (yalta::monitor::ReplayMode *replay = window.replayMode())
            replay->session()->seek(replay->session()->count());
        // Queued, so that the layout requests posted by show() are handled first.
        QTimer::singleShot(0, &window, [&window, &options] {
            // The composite windows are docks of the main window: only a floated one is a
            // window of its own, drawn below it.
            QList<QWidget *> composites;
            if (yalta::monitor::RunMode *run = window.runMode())
                for (const auto &[id, composite] : run->compositeWindows()->windows())
                    if (composite->isVisible() && composite->isFloating())
                        composites.append(composite);
            if (yalta::monitor::ReplayMode *replay = window.replayMode())
                for (const auto &[id, composite] : replay->compositeWindows()->windows())
                    if (composite->isVisible() && composite->isFloating())
                        composites.append(composite);
            const yalta::Status saved =
                saveScreenshot(window, composites, QFile::decodeName(options.screenshot.c_str()));
            if (!saved.ok())
                std::cerr << "yalta-studio: " << saved.error() << '\n';
            QApplication::exit(saved.ok() ? 0 : 1);
        });
        return QApplication::exec();
    }

    window.readSettings();
    window.show();
    if (file.isEmpty())
        window.recoverAutosave(); // an untitled plan's edits left by a crash
    if (!opened.ok())
        QMessageBox::warning(&window, QObject::tr("Open plan"),
                             QString::fromStdString(opened.error()));
    else if (!running.ok())
        QMessageBox::warning(&window, QObject::tr("Run"), QString::fromStdString(running.error()));
    else if (yalta::monitor::RunMode *run = window.runMode())
        run->session()->clock().play();
    else if (yalta::monitor::ReplayMode *replay = window.replayMode())
        replay->session()->play();
    return QApplication::exec();
}
