#pragma once

#include "monitor/run_environment.h"

#include <QDialog>

class QLineEdit;
class QRadioButton;

namespace yalta::monitor {

// Run ▸ Environment: the simulated world, the world with a script, or a robot (URL and
// bridge file). The fields that do not apply are disabled; OK needs the files the choice
// needs.
class RunEnvironmentDialog : public QDialog {
    Q_OBJECT

public:
    explicit RunEnvironmentDialog(const RunEnvironment &environment, QWidget *parent = nullptr);

    RunEnvironment environment() const;

private:
    void update();
    QLineEdit *fileField(const QString &name, const QString &filter, QWidget *row);

    QRadioButton *m_world = nullptr;
    QRadioButton *m_script = nullptr;
    QRadioButton *m_robot = nullptr;
    QLineEdit *m_worldFile = nullptr;
    QLineEdit *m_scriptFile = nullptr;
    QLineEdit *m_robotUrl = nullptr;
    QLineEdit *m_bridgeFile = nullptr;
    QWidget *m_ok = nullptr;
};

} // namespace yalta::monitor
