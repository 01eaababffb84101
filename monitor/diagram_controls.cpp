#include "monitor/diagram_controls.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/control_button_item.h"
#include "monitor/operator_choices.h"
#include "monitor/run_session.h"

#include <algorithm>

namespace yalta::monitor {

namespace {

constexpr double kGap = 3.0;

} // namespace

DiagramControls::DiagramControls(RunSession *session,
                                 editor::diagram::DiagramScene *scene,
                                 QString prefix,
                                 QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_scene(scene)
    , m_prefix(std::move(prefix)) {
    connect(session, &RunSession::reacted, this, &DiagramControls::refresh);
    connect(session, &RunSession::stateChanged, this, &DiagramControls::refresh);
    connect(session, &RunSession::robotReported, this, &DiagramControls::refresh);
    refresh();
}

DiagramControls::~DiagramControls() {
    for (const QPointer<ControlButtonItem> &b : m_buttons)
        delete b.data();
}

ControlButtonItem *DiagramControls::button(const QString &name) const {
    for (const QPointer<ControlButtonItem> &b : m_buttons)
        if (b && b->isVisible() && b->name() == name)
            return b;
    return nullptr;
}

std::vector<ControlButtonItem *> DiagramControls::buttons() const {
    std::vector<ControlButtonItem *> shown;
    for (const QPointer<ControlButtonItem> &b : m_buttons)
        if (b && b->isVisible())
            shown.push_back(b);
    return shown;
}

editor::diagram::NodeItem *DiagramControls::localItem(const std::string &runId) const {
    const std::string prefix = m_prefix.toStdString();
    if (!m_scene || runId.compare(0, prefix.size(), prefix) != 0)
        return nullptr;
    const std::string local = runId.substr(prefix.size());
    return local.find(':') == std::string::npos ? m_scene->nodeItem(local) : nullptr;
}

void DiagramControls::refresh() {
    // What the run waits for, and in which state: rebuilt only when it changes. An item's
    // buttons are the same in every state (operator_choices.h), so they keep their places.
    QString key;
    for (const OperatorRow &row : operatorRows(m_session)) {
        key += row.key + QLatin1Char(' ') + row.state + QLatin1Char(' ');
        for (const OperatorChoice &choice : row.choices)
            key += choice.enabled ? QLatin1Char('1') : QLatin1Char('0');
        key += QLatin1Char('|');
    }
    if (key == m_shownKey)
        return;
    m_shownKey = key;
    rebuild();
}

void DiagramControls::clear() {
    // Later: a button may be rebuilt away from inside its own clicked().
    for (const QPointer<ControlButtonItem> &b : m_buttons) {
        if (!b)
            continue;
        b->hide();
        b->deleteLater();
    }
    m_buttons.clear();
}

ControlButtonItem *DiagramControls::add(editor::diagram::NodeItem *node,
                                        const QString &name,
                                        const QString &text,
                                        const QString &tip) {
    // Below the node's box (an alternative: beside its choice mark), after the buttons
    // already on it.
    const editor::diagram::NodeBox &box = node->box();
    QPointF at = box.markers.empty() || box.shape != editor::diagram::BoxShape::Alt
                     ? box.rect.bottomLeft() + QPointF(0, kGap)
                     : box.markers.front().topRight() + QPointF(kGap, 0);
    for (const QPointer<ControlButtonItem> &b : m_buttons)
        if (b && b->parentItem() == node)
            at.setX(std::max(at.x(), b->pos().x() + b->width() + kGap));
    auto *b = new ControlButtonItem(name, text, tip, node);
    b->setPos(at);
    m_buttons.emplace_back(b);
    return b;
}

void DiagramControls::rebuild() {
    clear();
    for (const OperatorRow &row : operatorRows(m_session)) {
        editor::diagram::NodeItem *node = localItem(row.node);
        if (!node)
            continue;
        for (const OperatorChoice &choice : row.choices) {
            ControlButtonItem *b = add(node, choice.name, choice.text, choice.tip);
            b->setEnabledLook(choice.enabled);
            const QString key = row.key;
            const QString state = row.state;
            const QString name = choice.name;
            // The state shown when the button went down is the one the click applies to.
            connect(b, &ControlButtonItem::pressed, this,
                    [this, key, state] { m_pressedState[key] = state; });
            connect(b, &ControlButtonItem::clicked, this, [this, key, name] {
                auto pressed = m_pressedState.find(key);
                if (pressed == m_pressedState.end())
                    return;
                const QString shown = pressed->second;
                m_pressedState.erase(pressed);
                const Status sent = pressChoice(m_session, key, shown, name);
                if (!sent.ok())
                    emit refused(QString::fromStdString(sent.error()));
            });
        }
    }
}

} // namespace yalta::monitor
