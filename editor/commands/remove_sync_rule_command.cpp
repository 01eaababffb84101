#include "editor/commands/remove_sync_rule_command.h"

#include "editor/commands/term_scope.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

namespace {

std::vector<lang::SyncRule> &
rulesOf(lang::Program &program, const std::string &scope, const std::string &name) {
    for (lang::SyncDecl &sync : *syncsIn(program, scope))
        if (sync.name.text == name)
            return sync.rules;
    Q_UNREACHABLE(); // redo() checked that the graph exists
}

} // namespace

RemoveSyncRuleCommand::RemoveSyncRuleCommand(PlanDocument *document,
                                             std::string syncName,
                                             std::size_t index,
                                             std::string scope)
    : PlanCommand(document, QCoreApplication::translate("commands", "Remove sync rule"))
    , m_syncName(std::move(syncName))
    , m_index(index)
    , m_scope(std::move(scope)) {}

void RemoveSyncRuleCommand::redo() {
    const lang::SyncDecl *sync = findSyncIn(program(), m_scope, m_syncName);
    if (!applies(sync && m_index < sync->rules.size()))
        return;
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::SyncRule> &rules = rulesOf(edited, m_scope, m_syncName);
        m_rule = rules[m_index];
        rules.erase(rules.begin() + static_cast<std::ptrdiff_t>(m_index));
    });
}

void RemoveSyncRuleCommand::undo() {
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::SyncRule> &rules = rulesOf(edited, m_scope, m_syncName);
        rules.insert(rules.begin() + static_cast<std::ptrdiff_t>(m_index), *m_rule);
    });
}

} // namespace yalta::editor::commands
