#pragma once

// Run mode in the real main window, for the monitor's tests: a plan and a world written
// to a temporary folder, opened, and run; helpers to find the operator's buttons.

#include "app/studio/main_window.h"
#include "editor/diagram_pane.h"
#include "monitor/operator_dock.h"
#include "monitor/run_mode.h"
#include "monitor/run_session.h"
#include "tests/editor/plan_files.h"

#include <QCoreApplication>
#include <QEvent>
#include <QObject>
#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace yalta::monitor::test {

class RunFixture : public testing::Test {
protected:
    // Opens the plan and starts Run mode in the world (the embedded one when empty).
    void start(const std::string &plan, const std::string &world = {}) {
        const QString planPath = m_files.write(QStringLiteral("plan.yalta"), plan);
        const QString worldPath =
            world.empty() ? QString() : m_files.write(QStringLiteral("w.world.json"), world);
        startFile(planPath, worldPath.toStdString());
    }
    void startFile(const QString &planPath, const std::string &worldPath = {}) {
        m_window = std::make_unique<studio::MainWindow>();
        ASSERT_TRUE(m_window->openFile(planPath).ok());
        const Status started = m_window->startRun(worldPath);
        ASSERT_TRUE(started.ok()) << started.error();
        m_window->show();
    }
    RunMode *run() const { return m_window->runMode(); }
    RunSession *session() const { return run()->session(); }
    exec::NodeStatus statusOf(const std::string &id) const {
        return session()->controller().interpreter().status(id);
    }
    // The operator panel's button of that name, once the panel's rebuilt rows are in.
    QPushButton *button(const QString &name) const {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        return run()->operatorDock()->findChild<QPushButton *>(name);
    }
    // Clicks the button; false when the panel has no such enabled button.
    bool click(const QString &name) const {
        QPushButton *b = button(name);
        if (!b || !b->isEnabled())
            return false;
        QTest::mouseClick(b, Qt::LeftButton);
        return true;
    }
    // Steps reactions until pred holds; false if the run stops moving first.
    template<class Pred>
    bool stepUntil(Pred pred) {
        for (int i = 0; i < 10000; ++i) {
            if (pred())
                return true;
            if (!session()->controller().nextTime())
                return pred();
            session()->clock().step();
        }
        return false;
    }

    editor::test::PlanFiles m_files;
    std::unique_ptr<studio::MainWindow> m_window;
};

// One arm in an empty cell (the controller tests' world): bras1 at the origin.
inline std::string armWorld(const std::string &malePosition = "[0.5, 0, 0]",
                            const std::string &facts = R"([["free", "bras1"]])") {
    return R"({"classes": {"arm": {}, "thing": {}},
  "objects": {"bras1": {"class": "arm", "effector": true, "position": [0, 0, 0],
                        "speed": 0.5, "reach": 2.0},
              "male": {"class": "thing", "position": )"
           + malePosition + R"(}},
  "facts": )"
           + facts + "}";
}

// The classes of the operator tests: a move and a grasp, each with a `mode` parameter.
inline const std::string kClasses = R"((relation free 1)
(relation holds 2)
(event go_on "the operator lets the plan go on")
(class aller (kind atomic) (params effecteur ou mode) (duration 0 10)
  (primitive move (effector effecteur) (target ou)))
(class prendre (kind atomic) (params effecteur quoi mode) (duration 0 5)
  (primitive grasp (effector effecteur) (object quoi))
  (pre (free effecteur)) (effects (add (holds effecteur quoi)) (del (free effecteur))))
)";

// bras1 goes to (0.5, 0, 0), then takes the male connector there.
inline const std::string kFetch =
    kClasses + R"((action go aller (effecteur "bras1") (ou (vec 0.5 0 0)) (mode "auto"))
(action take prendre (effecteur "bras1") (quoi "male") (mode "auto"))
(plan fetch (params) (seq (act ActAtom go) (act ActAtom take)))
)";

} // namespace yalta::monitor::test
