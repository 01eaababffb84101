#include "monitor/operator_choices.h"

#include "monitor/run_node.h"
#include "monitor/run_session.h"

#include <QCoreApplication>

namespace yalta::monitor {

namespace {

QString tr(const char *text) {
    return QCoreApplication::translate("OperatorChoice", text);
}

// An action's five slots, in their fixed order; those that do not apply in `state` are
// disabled.
void addActionChoices(RunSession *session, const std::string &action, OperatorRow &row) {
    const bool trapped =
        row.state == QLatin1String("trapped") || row.state == QLatin1String("halted");
    const bool manual = row.state == QLatin1String("manual");
    const bool running = row.state == QLatin1String("running");
    auto word = [&](const char *verb, const QString &text, const QString &tip, bool enabled) {
        const std::string v = verb;
        row.choices.push_back(
            {QLatin1String(verb) + QLatin1Char('_') + QString::fromStdString(action), text, tip,
             enabled, [session, action, v] {
                 session->operatorCommands().actOn(action, v);
             }});
    };
    word("stop", tr("Stop"), tr("Stop the running action (it traps)"), running);
    word("end", tr("End"), tr("Declare the manual action ended"), manual);
    word("redo", tr("Redo"), tr("Start the action again from its precondition"), trapped);
    word("back", tr("Back"), tr("Resume the action where it was stopped (only after a stop)"),
         row.state == QLatin1String("halted"));
    word("terminate", tr("Terminate"), tr("Give the action up as ended"), trapped || manual);
}

std::optional<OperatorRow> rowFor(RunSession *session, const exec::Waiting &waiting) {
    OperatorRow row;
    row.node = session->shownId(waiting.node);
    const QString name = QString::fromStdString(waiting.name);
    const std::string subject = waiting.name;
    if (waiting.what == "alt") {
        row.key = QStringLiteral("alt ") + name;
        row.label = tr("Alternative %1").arg(name);
        row.state = QStringLiteral("pending");
        const RunNode run = findRunNode(session->program(), row.node);
        const int branches = run.node ? static_cast<int>(run.node->children.size()) : 0;
        for (int i = 1; i <= branches; ++i)
            row.choices.push_back({QStringLiteral("branch_%1_%2").arg(name).arg(i),
                                   tr("Branch %1").arg(i), tr("Take branch %1").arg(i), true,
                                   [session, subject, i] {
                                       session->operatorCommands().chooseBranch(subject, i);
                                   }});
    } else if (waiting.what == "event") {
        row.key = QStringLiteral("event ") + name;
        row.label = tr("Event %1").arg(name);
        row.state = QStringLiteral("awaited");
        row.choices.push_back({QStringLiteral("event_") + name, tr("Send %1").arg(name),
                               tr("Send the event %1").arg(name), true, [session, subject] {
                                   session->operatorCommands().sendEvent(subject);
                               }});
    } else if (waiting.what == "action" && (waiting.state == "trap" || waiting.state == "exec")) {
        row.key = QStringLiteral("action ") + name;
        if (waiting.state == "trap")
            row.state = session->operatorCommands().halted(subject) ? QStringLiteral("halted")
                                                                    : QStringLiteral("trapped");
        else
            row.state = session->operatorCommands().manual(subject) ? QStringLiteral("manual")
                                                                    : QStringLiteral("running");
        row.waitsForOperator = row.state != QLatin1String("running");
        row.label = tr("%1 (%2)").arg(name, tr(row.state.toLatin1().constData()));
        addActionChoices(session, subject, row);
    } else {
        return std::nullopt;
    }
    return row;
}

} // namespace

std::vector<OperatorRow> operatorRows(RunSession *session) {
    std::vector<OperatorRow> rows;
    const control::Controller &controller = session->controller();
    for (const exec::Waiting &w : controller.waiting())
        if (std::optional<OperatorRow> row = rowFor(session, w))
            rows.push_back(std::move(*row));
    for (const std::string &action : controller.awaitingConfirmation()) {
        const QString name = QString::fromStdString(action);
        OperatorRow row;
        row.key = QStringLiteral("confirm ") + name;
        row.node = session->nodeOfAction(action);
        row.label = tr("%1 waits for confirmation").arg(name);
        row.state = QStringLiteral("confirm");
        row.choices.push_back({QStringLiteral("confirm_") + name, tr("Confirm"),
                               tr("Let the robot start %1").arg(name), true, [session, action] {
                                   session->operatorCommands().confirm(action);
                               }});
        rows.push_back(std::move(row));
    }
    return rows;
}

Status pressChoice(RunSession *session,
                   const QString &key,
                   const QString &shownState,
                   const QString &name) {
    const QString subject = key.section(QLatin1Char(' '), 1);
    for (const OperatorRow &row : operatorRows(session)) {
        if (row.key != key)
            continue;
        for (const OperatorChoice &choice : row.choices) {
            if (choice.name != name)
                continue;
            if (row.state != shownState || !choice.enabled)
                return Status::failure(
                    tr("%1 not sent: %2 is %3 now")
                        .arg(choice.text, subject, tr(row.state.toLatin1().constData()))
                        .toStdString());
            choice.press();
            return succeeded();
        }
    }
    QString verb = name.section(QLatin1Char('_'), 0, 0);
    if (!verb.isEmpty())
        verb[0] = verb[0].toUpper();
    return Status::failure(
        tr("%1 not sent: %2 no longer waits for the operator").arg(verb, subject).toStdString());
}

} // namespace yalta::monitor
