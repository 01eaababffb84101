#include "monitor/teleop_pad.h"

#include "monitor/run_session.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

namespace yalta::monitor {

namespace {

// The knowledge base's effectors: the objects whose `effector` attribute is true.
QStringList effectorsOf(const kb::KnowledgeBase &kb) {
    QStringList names;
    for (const std::string &name : kb.objectNames()) {
        std::optional<expr::Value> flag = kb.read(name + ".effector");
        if (flag && *flag == expr::Value(true))
            names << QString::fromStdString(name);
    }
    return names;
}

// What an effector can take: the bodies with a position that are not effectors.
QStringList graspablesOf(const kb::KnowledgeBase &kb) {
    QStringList names;
    for (const std::string &name : kb.objectNames()) {
        std::optional<expr::Value> at = kb.read(name + ".position");
        if (at && std::holds_alternative<expr::Vec3>(*at)
            && kb.read(name + ".effector") != std::optional<expr::Value>(true))
            names << QString::fromStdString(name);
    }
    return names;
}

} // namespace

TeleopPad::TeleopPad(RunSession *session, QWidget *parent)
    : QGroupBox(tr("Teleoperation"), parent)
    , m_session(session)
    , m_effector(new QComboBox(this))
    , m_step(new QDoubleSpinBox(this))
    , m_object(new QComboBox(this))
    , m_feedback(new QLabel(this)) {
    setObjectName(QStringLiteral("teleopPad"));
    m_effector->setObjectName(QStringLiteral("effectorCombo"));
    m_effector->setToolTip(tr("The effector the pad moves"));
    m_effector->addItems(effectorsOf(session->kb()));
    m_step->setObjectName(QStringLiteral("stepSpin"));
    m_step->setToolTip(tr("How far one press moves the effector (m)"));
    m_step->setRange(0.001, 0.5);
    m_step->setDecimals(3);
    m_step->setSingleStep(0.01);
    m_step->setValue(0.05);
    m_step->setSuffix(tr(" m"));
    m_feedback->setObjectName(QStringLiteral("teleopFeedback"));
    m_feedback->setWordWrap(true);
    // Two lines, always: a message of another length must not move the pad's buttons.
    m_feedback->setFixedHeight(2 * m_feedback->fontMetrics().lineSpacing());
    m_feedback->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);

    auto *grid = new QGridLayout(this);
    grid->addWidget(new QLabel(tr("Effector"), this), 0, 0);
    grid->addWidget(m_effector, 0, 1, 1, 2);
    grid->addWidget(new QLabel(tr("Step"), this), 1, 0);
    grid->addWidget(m_step, 1, 1, 1, 2);
    const char *axes[] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {-1, 1}) {
            const QString name = QString(sign < 0 ? QStringLiteral("-") : QStringLiteral("+"))
                                 + QLatin1String(axes[axis]);
            auto *button = new QPushButton(name, this);
            button->setObjectName(QStringLiteral("jog_") + name);
            button->setToolTip(
                tr("Move the effector by %1 step along %2")
                    .arg(sign < 0 ? tr("minus one") : tr("one"), QLatin1String(axes[axis])));
            grid->addWidget(button, 2 + axis, sign < 0 ? 1 : 2);
            connect(button, &QPushButton::clicked, this, [this, axis, sign] { jog(axis, sign); });
        }
        grid->addWidget(new QLabel(QLatin1String(axes[axis]), this), 2 + axis, 0);
    }
    m_object->setObjectName(QStringLiteral("objectCombo"));
    m_object->setToolTip(tr("The object Grasp takes"));
    m_object->addItems(graspablesOf(session->kb()));
    auto *grasp = new QPushButton(tr("Grasp"), this);
    grasp->setObjectName(QStringLiteral("graspButton"));
    grasp->setToolTip(tr("The effector takes the object (it must be within 2 cm)"));
    auto *release = new QPushButton(tr("Release"), this);
    release->setObjectName(QStringLiteral("releaseButton"));
    release->setToolTip(tr("The effector lets go of what it holds"));
    grid->addWidget(new QLabel(tr("Object"), this), 5, 0);
    grid->addWidget(m_object, 5, 1, 1, 2);
    grid->addWidget(grasp, 6, 1);
    grid->addWidget(release, 6, 2);
    connect(grasp, &QPushButton::clicked, this, &TeleopPad::grasp);
    connect(release, &QPushButton::clicked, this, &TeleopPad::release);
    grid->addWidget(m_feedback, 7, 0, 1, 3);
    connect(m_effector, &QComboBox::currentTextChanged, this, &TeleopPad::showPosition);
    connect(session, &RunSession::reacted, this, &TeleopPad::showPosition);
    showPosition();
}

void TeleopPad::jog(int axis, int sign) {
    double delta[3] = {0, 0, 0};
    delta[axis] = sign * m_step->value();
    const Status moved = m_session->teleoperation().jog(m_effector->currentText().toStdString(),
                                                        delta[0], delta[1], delta[2]);
    if (!moved.ok()) {
        m_feedback->setText(tr("Refused: %1").arg(QString::fromStdString(moved.error())));
        return;
    }
    showPosition();
}

void TeleopPad::grasp() {
    const QString effector = m_effector->currentText();
    const QString object = m_object->currentText();
    const Status taken =
        m_session->teleoperation().grasp(effector.toStdString(), object.toStdString());
    m_feedback->setText(taken.ok() ? tr("%1 holds %2").arg(effector, object)
                                   : tr("Refused: %1").arg(QString::fromStdString(taken.error())));
}

void TeleopPad::release() {
    const QString effector = m_effector->currentText();
    const std::string held = m_session->world().holding(effector.toStdString());
    const Status released = m_session->teleoperation().release(effector.toStdString());
    m_feedback->setText(released.ok()
                            ? tr("%1 released %2").arg(effector, QString::fromStdString(held))
                            : tr("Refused: %1").arg(QString::fromStdString(released.error())));
}

void TeleopPad::showPosition() {
    const std::string effector = m_effector->currentText().toStdString();
    std::optional<expr::Value> position =
        effector.empty() ? std::nullopt : m_session->kb().read(effector + ".position");
    m_feedback->setText(position ? tr("%1 at %2")
                                       .arg(QString::fromStdString(effector),
                                            QString::fromStdString(expr::valueText(*position)))
                                 : QString());
}

} // namespace yalta::monitor
