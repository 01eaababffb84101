#include "editor/commands/add_sync_rule_command.h"

#include "editor/commands/term_scope.h"

#include <QCoreApplication>
#include <algorithm>

namespace yalta::editor::commands {

namespace {

auto findSync(std::vector<lang::SyncDecl> &syncs, const std::string &name) {
    return std::find_if(syncs.begin(), syncs.end(),
                        [&name](const lang::SyncDecl &sync) { return sync.name.text == name; });
}

} // namespace

AddSyncRuleCommand::AddSyncRuleCommand(PlanDocument *document,
                                       std::string syncName,
                                       std::size_t index,
                                       lang::SyncRule rule,
                                       std::string scope)
    : PlanCommand(document, QCoreApplication::translate("commands", "Add sync rule"))
    , m_syncName(std::move(syncName))
    , m_index(index)
    , m_rule(std::move(rule))
    , m_scope(std::move(scope)) {}

void AddSyncRuleCommand::redo() {
    const lang::SyncDecl *sync = findSyncIn(program(), m_scope, m_syncName);
    const bool named = !m_syncName.empty() && m_syncName != "none" && !m_rule.first.text.empty()
                       && !m_rule.second.text.empty();
    const bool scoped = m_scope.empty() || scopeOwner(program(), m_scope);
    if (!applies(named && scoped && m_index <= (sync ? sync->rules.size() : 0)))
        return;
    m_declared = !sync;
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::SyncDecl> &syncs = *syncsIn(edited, m_scope);
        if (m_declared)
            syncs.push_back(lang::SyncDecl{lang::Name{m_syncName, {}}, {}, {}, {}});
        std::vector<lang::SyncRule> &rules = findSync(syncs, m_syncName)->rules;
        rules.insert(rules.begin() + static_cast<std::ptrdiff_t>(m_index), m_rule);
    });
}

void AddSyncRuleCommand::undo() {
    editDeclarations([this](lang::Program &edited) {
        std::vector<lang::SyncDecl> &syncs = *syncsIn(edited, m_scope);
        const auto sync = findSync(syncs, m_syncName);
        if (m_declared) {
            syncs.erase(sync);
            return;
        }
        sync->rules.erase(sync->rules.begin() + static_cast<std::ptrdiff_t>(m_index));
    });
}

} // namespace yalta::editor::commands
