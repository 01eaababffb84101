#pragma once

#include <QDockWidget>

class QComboBox;
class QLabel;
class QListWidget;
class QSlider;
class QToolButton;

namespace yalta::monitor {

class ReplaySession;

// The timeline of a replay (gui.md §3): a slider over the trace's reactions, buttons to
// go to the start, one reaction back, play or pause, one reaction forward and to the end,
// the playing speed, and the signals of the reaction at the slider's position.
class ReplayDock : public QDockWidget {
    Q_OBJECT

public:
    explicit ReplayDock(ReplaySession *session, QWidget *parent = nullptr);

    QSlider *slider() const { return m_slider; }
    QLabel *positionLabel() const { return m_label; }
    QListWidget *signalList() const { return m_signals; }

private:
    QToolButton *button(const QString &name, const QString &text, const QString &tip);
    void showPosition();

    ReplaySession *m_session;
    QSlider *m_slider;
    QLabel *m_label;
    QComboBox *m_speed;
    QToolButton *m_play;
    QListWidget *m_signals;
};

} // namespace yalta::monitor
