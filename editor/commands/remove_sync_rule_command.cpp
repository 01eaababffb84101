#include "editor/commands/remove_sync_rule_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

namespace {

std::vector<lang::SyncRule> &rulesOf(lang::Program &program, const std::string &name) {
    for (lang::SyncDecl &sync : program.syncs)
        if (sync.name.text == name)
            return sync.rules;
    Q_UNREACHABLE(); // redo() checked that the graph exists
}

} // namespace

RemoveSyncRuleCommand::RemoveSyncRuleCommand(PlanDocument *document,
                                             std::string syncName,
                                             std::size_t index)
    : PlanCommand(document, QCoreApplication::translate("commands", "Remove sync rule"))
    , m_syncName(std::move(syncName))
    , m_index(index) {}

void RemoveSyncRuleCommand::redo() {
    const lang::SyncDecl *sync = program().findSync(m_syncName);
    if (!applies(sync && m_index < sync->rules.size()))
        return;
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::SyncRule> &rules = rulesOf(edited, m_syncName);
        m_rule = rules[m_index];
        rules.erase(rules.begin() + static_cast<std::ptrdiff_t>(m_index));
    });
}

void RemoveSyncRuleCommand::undo() {
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::SyncRule> &rules = rulesOf(edited, m_syncName);
        rules.insert(rules.begin() + static_cast<std::ptrdiff_t>(m_index), *m_rule);
    });
}

} // namespace yalta::editor::commands
