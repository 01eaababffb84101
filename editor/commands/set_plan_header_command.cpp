#include "editor/commands/set_plan_header_command.h"

#include "editor/commands/declaration_table.h"
#include "editor/plan_snippet.h"

#include <QCoreApplication>
#include <set>

namespace yalta::editor::commands {

namespace {

// As written: the places the parser recorded do not count.
bool sameParams(const std::vector<lang::Binding> &a, const std::vector<lang::Binding> &b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].name.text != b[i].name.text
            || printExpression(a[i].value) != printExpression(b[i].value))
            return false;
    return true;
}

} // namespace

SetPlanHeaderCommand::SetPlanHeaderCommand(PlanDocument *document,
                                           std::string name,
                                           std::vector<lang::Binding> params)
    : PlanCommand(document, QCoreApplication::translate("commands", "Set plan parameters"))
    , m_name(std::move(name))
    , m_params(std::move(params)) {}

Status SetPlanHeaderCommand::check(const std::string &name,
                                   const std::vector<lang::Binding> &params) {
    const auto noName = [](const std::string &text) {
        return Status::failure("'" + text
                               + "' is no name: a letter or '_', then letters, digits, '_' or '-'");
    };
    if (!isDeclaredName(name))
        return noName(name);
    std::set<std::string> seen;
    for (const lang::Binding &param : params) {
        if (!isDeclaredName(param.name.text))
            return noName(param.name.text);
        if (!seen.insert(param.name.text).second)
            return Status::failure("the plan has a parameter '" + param.name.text + "' already");
    }
    return succeeded();
}

void SetPlanHeaderCommand::redo() {
    const std::optional<lang::PlanDecl> &plan = program().plan;
    if (!applies(plan && check(m_name, m_params).ok()
                 && (plan->name.text != m_name || !sameParams(plan->params, m_params))))
        return;
    m_oldName = plan->name.text;
    m_oldParams = plan->params;
    set(m_name, m_params);
}

void SetPlanHeaderCommand::undo() {
    set(m_oldName, m_oldParams);
}

void SetPlanHeaderCommand::set(const std::string &name, const std::vector<lang::Binding> &params) {
    editDeclarations([&name, &params](lang::Program &program) {
        program.plan->name.text = name;
        program.plan->params = params;
    });
}

} // namespace yalta::editor::commands
