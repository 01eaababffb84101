#pragma once

#include <QDockWidget>
#include <QString>

class QComboBox;
class QPushButton;
class QVBoxLayout;

namespace yalta::monitor {

class RunSession;
class TeleopPad;

// The operator panel (gui.md §3, control.md §4): what the run waits for, as buttons — the
// branches of each pending alternative, each awaited event, Redo / Back / Terminate for a
// trapped action (Back only when it was halted on the robot), Stop for a running one and
// End for a manual one, Confirm for a `semi` start — beside Interrupt all / Resume, a
// list of every declared event to send, and the teleoperation pad. The waiting buttons
// are rebuilt only when what the run waits for changes. Buttons are named after what
// they send ("branch_1_2", "event_ev", "redo_a.b", ...), for tests and scripting.
class OperatorDock : public QDockWidget {
    Q_OBJECT

public:
    explicit OperatorDock(RunSession *session, QWidget *parent = nullptr);

    TeleopPad *teleopPad() const { return m_pad; }
    QComboBox *eventCombo() const { return m_events; }
    // Rebuilds the waiting buttons if what the run waits for changed.
    void refresh();

private:
    QString waitingKey() const;
    void rebuild();
    QPushButton *
    addButton(QWidget *row, const QString &name, const QString &text, const QString &tip);

    RunSession *m_session;
    QWidget *m_waiting;
    QVBoxLayout *m_waitingLayout;
    QComboBox *m_events;
    TeleopPad *m_pad;
    QString m_shownKey;
};

} // namespace yalta::monitor
