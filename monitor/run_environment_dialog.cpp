#include "monitor/run_environment_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace yalta::monitor {

RunEnvironmentDialog::RunEnvironmentDialog(const RunEnvironment &environment, QWidget *parent)
    : QDialog(parent) {
    setWindowTitle(tr("Run Environment"));
    setObjectName(QStringLiteral("runEnvironmentDialog"));
    auto *layout = new QVBoxLayout(this);
    m_world = new QRadioButton(tr("&Simulated world"), this);
    m_script = new QRadioButton(tr("Simulated world with a s&cript"), this);
    m_robot = new QRadioButton(tr("&Robot (ROS 2, rosbridge)"), this);
    m_robot->setObjectName(QStringLiteral("robotChoice"));
    auto *form = new QFormLayout;
    auto *worldRow = new QWidget(this);
    m_worldFile = fileField(tr("World file"), tr("World files (*.json)"), worldRow);
    m_worldFile->setPlaceholderText(tr("the embedded world"));
    auto *scriptRow = new QWidget(this);
    m_scriptFile = fileField(tr("Script"), tr("Scripts (*.env *.txt);;All files (*)"), scriptRow);
    m_robotUrl = new QLineEdit(environment.robotUrl, this);
    m_robotUrl->setObjectName(QStringLiteral("robotUrl"));
    auto *bridgeRow = new QWidget(this);
    m_bridgeFile = fileField(tr("Bridge file"), tr("Bridge files (*.bridge.json)"), bridgeRow);
    m_bridgeFile->setObjectName(QStringLiteral("bridgeFile"));
    m_worldFile->setText(environment.worldFile);
    m_scriptFile->setText(environment.scriptFile);
    m_bridgeFile->setText(environment.bridgeFile);
    form->addRow(tr("World file:"), worldRow);
    form->addRow(tr("Script:"), scriptRow);
    form->addRow(tr("Robot URL:"), m_robotUrl);
    form->addRow(tr("Bridge file:"), bridgeRow);
    layout->addWidget(m_world);
    layout->addWidget(m_script);
    layout->addWidget(m_robot);
    layout->addLayout(form);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    (environment.kind == RunEnvironment::Kind::Robot    ? m_robot
     : environment.kind == RunEnvironment::Kind::Script ? m_script
                                                        : m_world)
        ->setChecked(true);
    for (QRadioButton *b : {m_world, m_script, m_robot})
        connect(b, &QRadioButton::toggled, this, &RunEnvironmentDialog::update);
    for (QLineEdit *e : {m_scriptFile, m_robotUrl, m_bridgeFile})
        connect(e, &QLineEdit::textChanged, this, &RunEnvironmentDialog::update);
    update();
}

QLineEdit *
RunEnvironmentDialog::fileField(const QString &name, const QString &filter, QWidget *row) {
    auto *h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    auto *edit = new QLineEdit(row);
    auto *browse = new QPushButton(tr("Browse…"), row);
    h->addWidget(edit);
    h->addWidget(browse);
    connect(browse, &QPushButton::clicked, this, [this, edit, name, filter] {
        const QString file = QFileDialog::getOpenFileName(this, name, edit->text(), filter);
        if (!file.isEmpty())
            edit->setText(file);
    });
    return edit;
}

void RunEnvironmentDialog::update() {
    const bool robot = m_robot->isChecked();
    m_worldFile->parentWidget()->setEnabled(true); // every environment has a KB
    m_scriptFile->parentWidget()->setEnabled(m_script->isChecked());
    m_robotUrl->setEnabled(robot);
    m_bridgeFile->parentWidget()->setEnabled(robot);
    m_ok->setEnabled(
        m_world->isChecked() || (m_script->isChecked() && !m_scriptFile->text().isEmpty())
        || (robot && !m_robotUrl->text().isEmpty() && !m_bridgeFile->text().isEmpty()));
}

RunEnvironment RunEnvironmentDialog::environment() const {
    RunEnvironment e;
    e.kind = m_robot->isChecked()    ? RunEnvironment::Kind::Robot
             : m_script->isChecked() ? RunEnvironment::Kind::Script
                                     : RunEnvironment::Kind::World;
    e.worldFile = m_worldFile->text();
    e.scriptFile = m_scriptFile->text();
    e.robotUrl = m_robotUrl->text();
    e.bridgeFile = m_bridgeFile->text();
    return e;
}

} // namespace yalta::monitor
