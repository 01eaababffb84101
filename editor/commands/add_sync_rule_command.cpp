#include "editor/commands/add_sync_rule_command.h"

#include <QCoreApplication>
#include <algorithm>

namespace yalta::editor::commands {

namespace {

auto findSync(lang::Program &program, const std::string &name) {
    return std::find_if(program.syncs.begin(), program.syncs.end(),
                        [&name](const lang::SyncDecl &sync) { return sync.name.text == name; });
}

} // namespace

AddSyncRuleCommand::AddSyncRuleCommand(PlanDocument *document,
                                       std::string syncName,
                                       std::size_t index,
                                       lang::SyncRule rule)
    : PlanCommand(document, QCoreApplication::translate("commands", "Add sync rule"))
    , m_syncName(std::move(syncName))
    , m_index(index)
    , m_rule(std::move(rule)) {}

void AddSyncRuleCommand::redo() {
    const lang::SyncDecl *sync = program().findSync(m_syncName);
    const bool named = !m_syncName.empty() && m_syncName != "none" && !m_rule.first.text.empty()
                       && !m_rule.second.text.empty();
    if (!applies(named && m_index <= (sync ? sync->rules.size() : 0)))
        return;
    m_declared = !sync;
    editDeclarations([this](lang::Program &edited) {
        if (m_declared)
            edited.syncs.push_back(lang::SyncDecl{lang::Name{m_syncName, {}}, {}, {}, {}});
        std::vector<lang::SyncRule> &rules = findSync(edited, m_syncName)->rules;
        rules.insert(rules.begin() + static_cast<std::ptrdiff_t>(m_index), m_rule);
    });
}

void AddSyncRuleCommand::undo() {
    editDeclarations([this](lang::Program &edited) {
        const auto sync = findSync(edited, m_syncName);
        if (m_declared) {
            edited.syncs.erase(sync);
            return;
        }
        sync->rules.erase(sync->rules.begin() + static_cast<std::ptrdiff_t>(m_index));
    });
}

} // namespace yalta::editor::commands
