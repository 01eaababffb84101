// yalta_simulation_screenshot PLAN OUT.png [--explore] [--world W.json] [--script S]:
// opens PLAN in the main window, simulates it in the Simulation view, and renders the
// window to OUT.png once the chart is in, for looking at the view (cli.md §4 gives
// yalta-studio no such option). Not a test: run it by hand, under xvfb-run or offscreen.

#include "app/studio/main_window.h"
#include "simulation/simulation_dock.h"

#include <QApplication>
#include <QSignalSpy>
#include <QTimer>
#include <cstdio>

int main(int argc, char **argv) {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const QStringList args = QApplication::arguments();
    if (args.size() < 3) {
        std::fprintf(stderr, "usage: yalta_simulation_screenshot PLAN OUT.png [--explore] "
                             "[--world W.json] [--script S]\n");
        return 2;
    }
    yalta::studio::MainWindow window;
    const yalta::Status opened = window.openFile(args[1]);
    if (!opened.ok()) {
        std::fprintf(stderr, "%s\n", opened.error().c_str());
        return 1;
    }
    yalta::simulation::SimulationDock *dock = window.simulationDock();
    for (int i = 3; i + 1 < args.size(); ++i) {
        if (args[i] == QLatin1String("--world"))
            dock->setWorldPath(args[i + 1]);
        else if (args[i] == QLatin1String("--script"))
            dock->setScriptPath(args[i + 1]);
    }
    window.resize(1500, 950);
    window.show();
    window.resizeDocks({dock}, {430}, Qt::Vertical);
    QSignalSpy finished(dock, &yalta::simulation::SimulationDock::finished);
    const yalta::Status started = dock->simulate(args.contains(QStringLiteral("--explore")));
    if (!started.ok()) {
        std::fprintf(stderr, "%s\n", started.error().c_str());
        return 1;
    }
    dock->show();
    dock->raise();
    if (!finished.wait(120'000))
        return 1;
    QApplication::processEvents();
    return window.grab().save(args[2]) ? 0 : 1;
}
