#include "editor/commands/set_actual_command.h"

#include "editor/commands/term_scope.h"
#include "editor/plan_snippet.h"

#include <QCoreApplication>
#include <algorithm>

namespace yalta::editor::commands {

namespace {

lang::ActionDecl &
instanceOf(lang::Program &program, const std::string &scope, const std::string &name) {
    for (lang::ActionDecl &action : *instancesIn(program, scope))
        if (action.name.text == name)
            return action;
    Q_UNREACHABLE(); // redo() checked that the instance exists
}

} // namespace

SetActualCommand::SetActualCommand(PlanDocument *document,
                                   std::string instance,
                                   std::string param,
                                   const std::string &expression,
                                   std::string scope)
    : PlanCommand(document, QCoreApplication::translate("commands", "Set parameter"))
    , m_instance(std::move(instance))
    , m_param(std::move(param))
    , m_scope(std::move(scope))
    , m_value(parseExpression(expression)) {}

void SetActualCommand::redo() {
    const lang::ActionDecl *action = findInstance(program(), m_scope, m_instance);
    if (!applies(action && m_value && !m_param.empty()))
        return;
    const auto it = std::find_if(action->actuals.begin(), action->actuals.end(),
                                 [this](const lang::Binding &b) { return b.name.text == m_param; });
    m_index = static_cast<std::size_t>(it - action->actuals.begin());
    m_old = it == action->actuals.end() ? std::nullopt : std::optional<lang::Binding>(*it);
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::Binding> &actuals = instanceOf(edited, m_scope, m_instance).actuals;
        if (m_old)
            actuals[m_index].value = *m_value;
        else
            actuals.push_back(lang::Binding{lang::Name{m_param, {}}, *m_value});
    });
}

void SetActualCommand::undo() {
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::Binding> &actuals = instanceOf(edited, m_scope, m_instance).actuals;
        if (m_old)
            actuals[m_index] = *m_old;
        else
            actuals.erase(actuals.begin() + static_cast<std::ptrdiff_t>(m_index));
    });
}

} // namespace yalta::editor::commands
