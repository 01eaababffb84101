// The operator's desk (issue 18): buttons that keep their places, a live run that asks
// before quitting, composite windows docked beside the plan, a run's status that says what
// is true, alarms that find their node, the Run menu's clock.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "monitor/alarm_dock.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/operator_choices.h"
#include "monitor/run_tool_bar.h"
#include "monitor/teleop_pad.h"
#include "tests/monitor/run_fixture.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTableWidget>

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

class OperatorDesk : public RunFixture {
protected:
    QAction *runMenuAction(const QString &name) const {
        for (QAction *menu : m_window->menuBar()->actions())
            if (menu->menu())
                for (QAction *action : menu->menu()->actions())
                    if (action->objectName() == name)
                        return action;
        return nullptr;
    }
    QString stateText() const { return run()->toolBar()->stateLabel()->text(); }
};

TEST_F(OperatorDesk, anActionsButtonsKeepTheirPlacesFromRunningToTrapped) {
    start(kFetch, armWorld());
    m_window->resize(1280, 800);
    session()->clock().runUntil(0.4);
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    // Running: the five slots are there, Stop alone enabled.
    QPushButton *stop = button(QStringLiteral("stop_go"));
    QPushButton *back = button(QStringLiteral("back_go"));
    ASSERT_NE(stop, nullptr);
    ASSERT_NE(back, nullptr);
    for (const char *name : {"end_go", "redo_go", "terminate_go"}) {
        ASSERT_NE(button(QLatin1String(name)), nullptr) << name;
        EXPECT_FALSE(button(QLatin1String(name))->isEnabled()) << name;
    }
    EXPECT_TRUE(stop->isEnabled());
    EXPECT_FALSE(back->isEnabled());
    const QRect stopAt = stop->geometry();
    const QRect backAt = back->geometry();

    ASSERT_TRUE(click(QStringLiteral("stop_go")));
    ASSERT_TRUE(stepUntil([&] { return statusOf("0.0") == NodeStatus::Trapped; }));

    // Trapped: the same buttons in the same places; Stop disabled where it was, Back on.
    EXPECT_EQ(button(QStringLiteral("stop_go")), stop);
    EXPECT_EQ(button(QStringLiteral("back_go")), back);
    EXPECT_EQ(stop->geometry(), stopAt);
    EXPECT_EQ(back->geometry(), backAt);
    EXPECT_FALSE(stop->isEnabled());
    EXPECT_TRUE(back->isEnabled());
    EXPECT_TRUE(button(QStringLiteral("redo_go"))->isEnabled());
}

TEST_F(OperatorDesk, aPressAimedAtAnotherStateIsRefusedWithAWord) {
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4);
    ASSERT_TRUE(click(QStringLiteral("stop_go")));
    ASSERT_TRUE(stepUntil([&] { return statusOf("0.0") == NodeStatus::Trapped; }));
    // Stop pressed while the action was shown running, released once it is halted.
    const Status late = pressChoice(session(), QStringLiteral("action go"),
                                    QStringLiteral("running"), QStringLiteral("stop_go"));
    ASSERT_FALSE(late.ok());
    EXPECT_EQ(late.error(), "Stop not sent: go is halted now");
    // A row that no longer waits refuses too.
    const Status gone = pressChoice(session(), QStringLiteral("event nosuch"),
                                    QStringLiteral("awaited"), QStringLiteral("event_nosuch"));
    ASSERT_FALSE(gone.ok());
    EXPECT_EQ(gone.error(), "Event not sent: nosuch no longer waits for the operator");
    // The right state goes through.
    EXPECT_TRUE(pressChoice(session(), QStringLiteral("action go"), QStringLiteral("halted"),
                            QStringLiteral("back_go"))
                    .ok());
    EXPECT_TRUE(session()->clock().runToEnd());
}

TEST_F(OperatorDesk, aRowThatNoLongerWaitsStaysWhileThePointerIsOverThePanel) {
    start(kClasses + R"((action a aller (effecteur "bras1") (ou (vec 0.2 0 0)) (mode "auto"))
(plan p (params) (seq (react go_on) (alt 1 (seq (act ActAtom a)) (seq nothing))))
)",
          armWorld());
    EXPECT_FALSE(session()->clock().runToEnd());
    OperatorDock *dock = run()->operatorDock();
    TeleopPad *pad = dock->teleopPad();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
    QApplication::processEvents(); // the layouts
    const QRect padAt = pad->geometry();
    QPushButton *jog = pad->findChild<QPushButton *>(QStringLiteral("jog_+x"));
    ASSERT_NE(jog, nullptr);
    const QPoint jogAt = jog->mapTo(dock, QPoint());
    const QPoint jogInPad = jog->mapTo(pad, QPoint());
    EXPECT_TRUE(dock->waitingTitle()->text().contains(QStringLiteral("Waiting for the operator")));
    // The pointer is over the rows (what an enter event marks) when the event is sent.
    dock->waitingPanel()->setAttribute(Qt::WA_UnderMouse, true);
    ASSERT_TRUE(click(QStringLiteral("event_go_on")));
    EXPECT_FALSE(session()->clock().runToEnd());
    QApplication::processEvents();
    QPushButton *send = button(QStringLiteral("event_go_on"));
    ASSERT_NE(send, nullptr); // kept, greyed, in its place
    EXPECT_FALSE(send->isEnabled());
    ASSERT_NE(button(QStringLiteral("branch_1_1")), nullptr); // the new row, below
    EXPECT_GT(button(QStringLiteral("branch_1_1"))->mapTo(dock, QPoint()).y(),
              send->mapTo(dock, QPoint()).y());
    // The pointer leaves: the row goes; the pad never moved.
    dock->waitingPanel()->setAttribute(Qt::WA_UnderMouse, false);
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(dock->waitingPanel(), &leave);
    EXPECT_EQ(button(QStringLiteral("event_go_on")), nullptr);
    QApplication::processEvents();
    EXPECT_EQ(pad->pos(), padAt.topLeft());
    EXPECT_EQ(jog->mapTo(pad, QPoint()), jogInPad);
    EXPECT_EQ(jog->mapTo(dock, QPoint()), jogAt); // the panel did not scroll either
}

TEST_F(OperatorDesk, theStateLabelSaysTrappedAndWaitsOnlyWhenSomethingWaits) {
    start(kFetch, armWorld("[0.5, 0, 0]", "[]")); // bras1 not free: take traps
    session()->clock().runUntil(0.4);
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    // A running action does not wait for the operator.
    EXPECT_TRUE(run()->operatorDock()->waitingTitle()->text().contains(
        QStringLiteral("Nothing waits for the operator")));
    EXPECT_FALSE(session()->waitsForOperator());
    EXPECT_FALSE(session()->clock().runToEnd());
    ASSERT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    EXPECT_TRUE(stateText().endsWith(QStringLiteral("waiting for the operator, trapped: take")))
        << stateText().toStdString();
    EXPECT_TRUE(run()->operatorDock()->waitingTitle()->text().contains(
        QStringLiteral("Waiting for the operator")));
}

TEST_F(OperatorDesk, theClockRunsOnWhileTheRunWaitsForAScheduledInput) {
    const QString plan = m_files.write(QStringLiteral("plan.yalta"), kClasses + R"(
(plan p (params) (seq (react go_on)))
)");
    const QString script = m_files.write(QStringLiteral("s.env"), "at 20 send Revent(go_on)\n");
    m_window = std::make_unique<studio::MainWindow>();
    ASSERT_TRUE(m_window->openFile(plan).ok());
    ASSERT_TRUE(m_window->startRun({}, script.toStdString()).ok());
    session()->clock().setSpeed(100.0);
    QSignalSpy moved(&session()->clock(), &RunClock::clockMoved);
    session()->clock().play();
    ASSERT_TRUE(moved.wait(5000));
    // No reaction yet: the last one is still at 0; the clock has moved, and the
    // controller's with it (issue 18 item 4: an operator input now reacts at that time).
    EXPECT_EQ(session()->controller().lastReactionTime(), 0.0);
    EXPECT_NEAR(session()->controller().time(), session()->clock().time(), 1e-6);
    EXPECT_GT(session()->clock().time(), 0.0);
    EXPECT_LT(session()->clock().time(), 20.0);
    EXPECT_TRUE(stateText().startsWith(QStringLiteral("  t = ")));
    EXPECT_FALSE(stateText().startsWith(QStringLiteral("  t = 0.00 s")));
    // At fastest, it jumps to the input.
    QSignalSpy reacted(session(), &RunSession::reacted);
    run()->toolBar()->speedCombo()->setCurrentIndex(run()->toolBar()->speedCombo()->count() - 1);
    ASSERT_TRUE(reacted.wait(5000));
    EXPECT_TRUE(session()->completed() || session()->clock().time() >= 20.0);
}

TEST_F(OperatorDesk, aConditionsAlarmSelectsItsCondNodeAndTheActionColumnElidesInTheMiddle) {
    start(kClasses + R"((condition odd (> *nosuch.value 1))
(plan p (params) (seq (cond (condition odd) (seq nothing) (condition T) (seq nothing))))
)",
          armWorld());
    session()->clock().runToEnd();
    QTableWidget *alarms = run()->alarmDock()->table();
    ASSERT_GE(alarms->rowCount(), 1);
    EXPECT_TRUE(alarms->item(0, 3)->text().startsWith(QStringLiteral("condition odd")))
        << alarms->item(0, 3)->text().toStdString();
    EXPECT_EQ(alarms->item(0, 0)->data(Qt::UserRole).toString(), QStringLiteral("0.0"));
    editor::diagram::DiagramScene *scene = m_window->diagramPane()->scene();
    scene->clearSelection();
    m_window->resize(1280, 800);
    QTest::mouseClick(alarms->viewport(), Qt::LeftButton, {},
                      alarms->visualItemRect(alarms->item(0, 0)).center());
    EXPECT_EQ(scene->selectedIds(), std::vector<std::string>{"0.0"});
    EXPECT_EQ(alarms->textElideMode(), Qt::ElideMiddle);
}

TEST_F(OperatorDesk, anAlarmsActionCarriesItsWholePathInItsTooltip) {
    start(kFetch, armWorld("[0.5, 0, 0]", "[]"));
    EXPECT_FALSE(session()->clock().runToEnd());
    QTableWidget *alarms = run()->alarmDock()->table();
    ASSERT_GE(alarms->rowCount(), 1);
    EXPECT_EQ(alarms->item(0, 1)->toolTip(), QStringLiteral("take"));
}

TEST_F(OperatorDesk, theRunMenuHasTheClockWithItsShortcutsAndLeaveReplayOnlyInReplay) {
    start(kFetch, armWorld());
    QAction *leaveReplay = runMenuAction(QStringLiteral("stopReplayAction"));
    ASSERT_NE(leaveReplay, nullptr);
    EXPECT_FALSE(leaveReplay->isEnabled());
    QAction *play = runMenuAction(QStringLiteral("runPlayAction"));
    QAction *pause = runMenuAction(QStringLiteral("runPauseAction"));
    QAction *step = runMenuAction(QStringLiteral("runStepAction"));
    ASSERT_NE(play, nullptr);
    ASSERT_NE(pause, nullptr);
    ASSERT_NE(step, nullptr);
    EXPECT_EQ(play->shortcut(), QKeySequence(Qt::Key_F5));
    EXPECT_EQ(pause->shortcut(), QKeySequence(Qt::SHIFT | Qt::Key_F5));
    EXPECT_EQ(step->shortcut(), QKeySequence(Qt::Key_F10));
    QMenu *speed = run()->toolBar()->speedMenu();
    ASSERT_NE(speed, nullptr);
    bool inRunMenu = false;
    for (QAction *menu : m_window->menuBar()->actions())
        if (menu->menu())
            inRunMenu = inRunMenu || menu->menu()->actions().contains(speed->menuAction());
    EXPECT_TRUE(inRunMenu);
    // Faster from the menu moves the combo, and the session's speed, one notch up.
    const int before = run()->toolBar()->speedCombo()->currentIndex();
    run()->toolBar()->fasterAction()->trigger();
    EXPECT_EQ(run()->toolBar()->speedCombo()->currentIndex(), before + 1);
    EXPECT_EQ(session()->clock().speed(), run()->toolBar()->speedCombo()->currentData().toDouble());
    EXPECT_EQ(run()->toolBar()->fasterAction()->shortcut(),
              QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Up));
    EXPECT_FALSE(leaveReplay->isEnabled());
    m_window->stopRun();
    EXPECT_EQ(runMenuAction(QStringLiteral("runPlayAction")), nullptr);
}

TEST_F(OperatorDesk, quittingALiveRunAsksAndCancelKeepsItGoing) {
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4);
    int asked = 0;
    m_window->setRunExitPrompt([&] {
        ++asked;
        return studio::MainWindow::RunExitChoice::Cancel;
    });
    session()->clock().play();
    EXPECT_FALSE(m_window->close());
    EXPECT_EQ(asked, 1);
    EXPECT_TRUE(m_window->isVisible());
    EXPECT_TRUE(session()->clock().playing()); // cancelled: the run goes on

    m_window->setRunExitPrompt([] { return studio::MainWindow::RunExitChoice::Quit; });
    EXPECT_TRUE(m_window->close());
}

TEST_F(OperatorDesk, quittingALiveRunCanSaveACheckpointFirst) {
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4);
    const QString checkpoint = m_files.path(QStringLiteral("c.yalta"));
    m_window->setRunExitPrompt(
        [] { return studio::MainWindow::RunExitChoice::SaveCheckpointAndQuit; });
    m_window->setCheckpointPathPrompt([&] { return checkpoint; });
    EXPECT_TRUE(m_window->close());
    EXPECT_TRUE(QFile::exists(checkpoint));
    EXPECT_TRUE(QFile::exists(m_files.path(QStringLiteral("c.world.json"))));
    // Cancelling the file dialog cancels the quit.
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4);
    m_window->setRunExitPrompt(
        [] { return studio::MainWindow::RunExitChoice::SaveCheckpointAndQuit; });
    m_window->setCheckpointPathPrompt([] { return QString(); });
    EXPECT_FALSE(m_window->close());
    // A completed run needs no question.
    m_window->setRunExitPrompt([] { return studio::MainWindow::RunExitChoice::Cancel; });
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_TRUE(m_window->close());
}

TEST_F(OperatorDesk, compositeWindowsAreDocksBesideThePlanTabbedNestedOnesToo) {
    startFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    m_window->resize(1280, 800);
    ASSERT_TRUE(session()->clock().runToEnd());
    const auto &windows = run()->compositeWindows()->windows();
    ASSERT_EQ(windows.size(), 3u);
    const QRect plan(m_window->diagramPane()->view()->mapTo(m_window.get(), QPoint()),
                     m_window->diagramPane()->view()->size());
    for (const auto &[id, window] : windows) {
        EXPECT_EQ(m_window->dockWidgetArea(window), Qt::LeftDockWidgetArea) << id.toStdString();
        EXPECT_FALSE(window->isFloating()) << id.toStdString();
        EXPECT_TRUE(window->features() & QDockWidget::DockWidgetFloatable);
        EXPECT_EQ(m_window->tabifiedDockWidgets(window).size(), 2) << id.toStdString();
        if (window->isVisible()) {
            const QRect at(window->mapTo(m_window.get(), QPoint()), window->size());
            EXPECT_FALSE(at.intersects(plan)) << id.toStdString();
        }
    }
    // The newest is in front.
    EXPECT_TRUE(windows.at(QStringLiteral("0.1"))->isVisible());
}

} // namespace
} // namespace yalta::monitor::test
