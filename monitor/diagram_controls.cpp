#include "monitor/diagram_controls.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/control_button_item.h"
#include "monitor/run_node.h"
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
    // What the run waits for, as the operator dock keys it: rebuilt only when it changes.
    QString key;
    const control::Controller &controller = m_session->controller();
    for (const exec::Waiting &w : controller.interpreter().waiting())
        key += QString::fromStdString(w.node + ' ' + w.what + ' ' + w.name + ' ' + w.state)
               + QStringLiteral(" %1%2|")
                     .arg(m_session->halted(w.name))
                     .arg(m_session->manual(w.name));
    for (const std::string &action : controller.awaitingConfirmation())
        key += QStringLiteral("confirm ") + QString::fromStdString(action) + QLatin1Char('|');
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
    RunSession *session = m_session;
    const control::Controller &controller = session->controller();
    for (const exec::Waiting &w : controller.interpreter().waiting()) {
        editor::diagram::NodeItem *node = localItem(w.node);
        if (!node)
            continue;
        const QString name = QString::fromStdString(w.name);
        const std::string subject = w.name;
        if (w.what == "alt") {
            const RunNode run = findRunNode(session->program(), w.node);
            const int branches = run.node ? static_cast<int>(run.node->children.size()) : 0;
            for (int i = 1; i <= branches; ++i)
                connect(add(node, QStringLiteral("branch_%1_%2").arg(name).arg(i),
                            tr("Branch %1").arg(i), tr("Take branch %1").arg(i)),
                        &ControlButtonItem::clicked, session,
                        [session, subject, i] { session->chooseBranch(subject, i); });
        } else if (w.what == "event") {
            connect(add(node, QStringLiteral("event_") + name, tr("Send %1").arg(name),
                        tr("Send the event %1").arg(name)),
                    &ControlButtonItem::clicked, session,
                    [session, subject] { session->sendEvent(subject); });
        } else if (w.what == "action" && (w.state == "trap" || w.state == "exec")) {
            auto word = [&](const char *verb, const QString &text, const QString &tip) {
                ControlButtonItem *b =
                    add(node, QLatin1String(verb) + QLatin1Char('_') + name, text, tip);
                const std::string v = verb;
                connect(b, &ControlButtonItem::clicked, session,
                        [session, subject, v] { session->actOn(subject, v); });
                return b;
            };
            if (w.state == "trap") {
                word("redo", tr("Redo"), tr("Start the action again from its precondition"));
                word("back", tr("Back"), tr("Resume the action where it was stopped"))
                    ->setEnabledLook(session->halted(w.name));
                word("terminate", tr("Terminate"), tr("Give the action up as ended"));
            } else if (session->manual(w.name)) {
                word("end", tr("End"), tr("Declare the manual action ended"));
                word("terminate", tr("Terminate"), tr("Give the manual action up"));
            } else {
                word("stop", tr("Stop"), tr("Stop the running action (it traps)"));
            }
        }
    }
    for (const std::string &action : controller.awaitingConfirmation()) {
        editor::diagram::NodeItem *node = localItem(session->nodeOfAction(action));
        if (!node)
            continue;
        const QString name = QString::fromStdString(action);
        connect(add(node, QStringLiteral("confirm_") + name, tr("Confirm"),
                    tr("Let the robot start %1").arg(name)),
                &ControlButtonItem::clicked, session,
                [session, action] { session->confirm(action); });
    }
}

} // namespace yalta::monitor
