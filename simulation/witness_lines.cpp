#include "simulation/witness_lines.h"

#include "expr/value.h"

#include <QObject>

namespace yalta::simulation {

namespace {

QString text(const std::string &s) {
    return QString::fromStdString(s);
}

QString choicesText(const std::vector<sim::Decision> &choices) {
    if (choices.empty())
        return QObject::tr("(no choice)");
    QStringList parts;
    for (const sim::Decision &d : choices)
        parts << text(sim::describe(d));
    return parts.join(QStringLiteral(", "));
}

QString runText(const sim::SimulationResult &result) {
    QString line =
        QObject::tr("%1 at %2 s after %3 reactions")
            .arg(text(sim::simOutcomeName(result.outcome)), text(expr::numberText(result.endTime)))
            .arg(result.steps);
    if (!result.detail.empty())
        line += QStringLiteral(": ") + text(result.detail);
    return line;
}

} // namespace

QString outcomeSummary(const SimulationOutcome &outcome) {
    if (!outcome.explored)
        return runText(outcome.result);
    const sim::ExploreResult &e = *outcome.explored;
    QString searched = e.executions == 1 ? QObject::tr("explored 1 execution")
                                         : QObject::tr("explored %1 executions").arg(e.executions);
    if (e.found)
        return QObject::tr("%1: a good execution exists (shown)").arg(searched);
    if (e.cancelled)
        return QObject::tr("%1: cancelled before a good execution was found").arg(searched);
    if (e.budgetExhausted)
        return QObject::tr("%1: no good execution within the budget").arg(searched);
    if (e.limitReached)
        return QObject::tr(
                   "%1: an execution reached the step or time limit, the search stops there")
            .arg(searched);
    return QObject::tr("%1: no good execution, every choice fails").arg(searched);
}

QStringList witnessLines(const SimulationOutcome &outcome) {
    QStringList lines;
    if (outcome.explored && outcome.explored->found) {
        const std::vector<sim::Decision> &choices = outcome.explored->shown.decisions;
        if (choices.empty())
            lines << QObject::tr("witness: no choice to make, the plan completes as it is");
        for (const sim::Decision &d : choices)
            lines << QObject::tr("witness: %1").arg(text(sim::describe(d)));
        return lines;
    }
    if (outcome.explored) {
        for (const sim::ExploredFailure &f : outcome.explored->failures)
            lines << QObject::tr("%1: %2: %3")
                         .arg(choicesText(f.choices), text(sim::simOutcomeName(f.outcome)),
                              text(f.why));
        return lines;
    }
    for (const sim::PreFailure &f : outcome.result.failures)
        lines << QObject::tr("failure: %1 at %2 s: %3 %4")
                     .arg(text(f.action), text(expr::numberText(f.time)), text(f.pre), text(f.why));
    if (!outcome.result.completed())
        lines << runText(outcome.result);
    else if (outcome.result.failures.empty())
        lines << QObject::tr("every precondition held: the plan completes");
    return lines;
}

} // namespace yalta::simulation
