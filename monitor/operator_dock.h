#pragma once

#include <QDockWidget>
#include <QString>
#include <map>

class QComboBox;
class QLabel;
class QPushButton;
class QVBoxLayout;

namespace yalta::monitor {

class RunSession;
class TeleopPad;

// The operator panel (gui.md §3, control.md §4): Interrupt all / Resume, a list of every
// declared event to send, the teleoperation pad, and below them what the run waits for,
// a row per waiting item (operator_choices.h): the branches of a pending alternative, an
// awaited event, Stop / End / Redo / Back / Terminate for an action, Confirm for a `semi`
// start.
//
// Buttons keep their places (issue 18): a row keeps its buttons while its item waits,
// disabled when they do not apply; a new row goes below the others; a row whose item no
// longer waits stays, greyed, while the pointer is over the panel, and goes when it leaves.
// A click applies to the state its row showed when the button went down, or is refused
// with refused(). Buttons are named after what they send ("branch_1_2", "event_ev",
// "redo_a.b", ...), for tests and scripting.
class OperatorDock : public QDockWidget {
    Q_OBJECT

public:
    explicit OperatorDock(RunSession *session, QWidget *parent = nullptr);

    TeleopPad *teleopPad() const { return m_pad; }
    QComboBox *eventCombo() const { return m_events; }
    QLabel *waitingTitle() const { return m_title; }
    QWidget *waitingPanel() const { return m_waiting; }
    // Brings the rows up to what the run waits for.
    void refresh();

signals:
    // A click that was not applied, and why, for the status bar.
    void refused(const QString &why);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct Row {
        QWidget *widget = nullptr;
        QLabel *label = nullptr;
        std::map<QString, QPushButton *> buttons;
        QString state;
        bool stale = false;
    };
    Row &addRow(const QString &key);
    void press(const QString &key, const QString &name);
    // Removes the rows of items that no longer wait, unless the pointer is over them.
    void sweep(bool force = false);
    QPushButton *
    addButton(QWidget *row, const QString &name, const QString &text, const QString &tip);

    RunSession *m_session;
    QLabel *m_title;
    QWidget *m_waiting;
    QVBoxLayout *m_waitingLayout;
    QLabel *m_nothing;
    QComboBox *m_events;
    TeleopPad *m_pad;
    std::map<QString, Row> m_rows;
    // The state each row showed when one of its buttons went down.
    std::map<QString, QString> m_pressedState;
};

} // namespace yalta::monitor
