#pragma once

// The Simulation view in the real main window, for its tests: plans and worlds written
// to a temporary folder, opened, and simulated to the end of the worker thread's job.

#include "app/studio/main_window.h"
#include "simulation/chart_bar_item.h"
#include "simulation/chart_scene.h"
#include "simulation/simulation_dock.h"
#include "tests/core/alternative_plans.h"
#include "tests/editor/plan_files.h"

#include <QListWidget>
#include <QSignalSpy>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace yalta::simulation::test {

using yalta::test::kEmptyWorld;
using yalta::test::kNoGoodBranch;
using yalta::test::kOneGoodBranch;

inline QString planPath(const char *name) {
    return QStringLiteral(YALTA_SOURCE_DIR "/plans/") + QLatin1String(name);
}

class SimulationFixture : public testing::Test {
protected:
    void openFile(const QString &path) {
        m_window = std::make_unique<studio::MainWindow>();
        const Status opened = m_window->openFile(path);
        ASSERT_TRUE(opened.ok()) << opened.error();
        m_window->show();
        dock()->show();
        dock()->raise();
    }
    void openText(const std::string &plan) {
        openFile(m_files.write(QStringLiteral("plan.yalta"), plan));
    }
    QString writeFile(const QString &name, const std::string &text) {
        return m_files.write(name, text);
    }
    SimulationDock *dock() const { return m_window->simulationDock(); }
    ChartScene *chart() const { return dock()->chartScene(); }

    // Starts a simulation and waits for its worker thread to hand the result over.
    void simulate(bool explore) {
        QSignalSpy finished(dock(), &SimulationDock::finished);
        const Status started = dock()->simulate(explore);
        ASSERT_TRUE(started.ok()) << started.error();
        ASSERT_TRUE(finished.wait(60'000)) << "the simulation did not end";
    }
    std::vector<ChartBarItem *> bars(ChartBarItem::Kind kind) const {
        std::vector<ChartBarItem *> found;
        for (ChartBarItem *bar : chart()->bars())
            if (bar->kind() == kind)
                found.push_back(bar);
        return found;
    }
    ChartBarItem *bar(const QString &label) const {
        for (ChartBarItem *b : chart()->bars())
            if (b->label() == label)
                return b;
        return nullptr;
    }
    QStringList witness() const {
        QStringList lines;
        for (int i = 0; i < dock()->witnessList()->count(); ++i)
            lines << dock()->witnessList()->item(i)->text();
        return lines;
    }

    editor::test::PlanFiles m_files;
    std::unique_ptr<studio::MainWindow> m_window;
};

} // namespace yalta::simulation::test
