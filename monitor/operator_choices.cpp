#include "monitor/operator_choices.h"

#include "monitor/run_node.h"
#include "monitor/run_session.h"

#include <QCoreApplication>

namespace yalta::monitor {

namespace {

QString tr(const char *text) {
    return QCoreApplication::translate("OperatorChoice", text);
}

} // namespace

std::vector<OperatorChoice>
choicesFor(RunSession *session, const exec::Waiting &waiting, const std::string &altNodeId) {
    std::vector<OperatorChoice> choices;
    const QString name = QString::fromStdString(waiting.name);
    const std::string subject = waiting.name;
    if (waiting.what == "alt") {
        const RunNode run = findRunNode(session->program(), altNodeId);
        const int branches = run.node ? static_cast<int>(run.node->children.size()) : 0;
        for (int i = 1; i <= branches; ++i)
            choices.push_back({QStringLiteral("branch_%1_%2").arg(name).arg(i),
                               tr("Branch %1").arg(i), tr("Take branch %1").arg(i), true,
                               [session, subject, i] {
                                   session->chooseBranch(subject, i);
                               }});
    } else if (waiting.what == "event") {
        choices.push_back({QStringLiteral("event_") + name, tr("Send %1").arg(name),
                           tr("Send the event %1").arg(name), true, [session, subject] {
                               session->sendEvent(subject);
                           }});
    } else if (waiting.what == "action" && (waiting.state == "trap" || waiting.state == "exec")) {
        auto word = [&](const char *verb, const QString &text, const QString &tip, bool enabled) {
            const std::string v = verb;
            choices.push_back({QLatin1String(verb) + QLatin1Char('_') + name, text, tip, enabled,
                               [session, subject, v] {
                                   session->actOn(subject, v);
                               }});
        };
        if (waiting.state == "trap") {
            word("redo", tr("Redo"), tr("Start the action again from its precondition"), true);
            word("back", tr("Back"), tr("Resume the action where it was stopped"),
                 session->halted(waiting.name));
            word("terminate", tr("Terminate"), tr("Give the action up as ended"), true);
        } else if (session->manual(waiting.name)) {
            word("end", tr("End"), tr("Declare the manual action ended"), true);
            word("terminate", tr("Terminate"), tr("Give the manual action up"), true);
        } else {
            word("stop", tr("Stop"), tr("Stop the running action (it traps)"), true);
        }
    }
    return choices;
}

OperatorChoice confirmChoice(RunSession *session, const std::string &action) {
    const QString name = QString::fromStdString(action);
    return {QStringLiteral("confirm_") + name, tr("Confirm"),
            tr("Let the robot start %1").arg(name), true, [session, action] {
                session->confirm(action);
            }};
}

} // namespace yalta::monitor
