#include "editor/commands/delete_node_command.h"

#include "editor/commands/node_path.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

DeleteNodeCommand::DeleteNodeCommand(PlanDocument *document, std::string nodeId)
    : PlanCommand(document, QCoreApplication::translate("commands", "Delete"))
    , m_nodeId(std::move(nodeId)) {
    if (const std::optional<ChildPlace> place = placeOf(m_nodeId)) {
        m_seqId = place->parentId;
        m_index = place->index;
    }
}

void DeleteNodeCommand::redo() {
    const lang::Node *seq = m_seqId.empty() ? nullptr : node(m_seqId);
    if (!applies(seq && seq->kind == lang::NodeKind::Seq && m_index < seq->children.size()))
        return;
    editTerm(m_seqId, [this](lang::Node &target) {
        const auto at = target.children.begin() + static_cast<std::ptrdiff_t>(m_index);
        m_removed = std::move(*at);
        m_leftNothing = target.children.size() == 1;
        if (m_leftNothing)
            *at = lang::Node{};
        else
            target.children.erase(at);
    });
}

void DeleteNodeCommand::undo() {
    editTerm(m_seqId, [this](lang::Node &target) {
        const auto at = target.children.begin() + static_cast<std::ptrdiff_t>(m_index);
        if (m_leftNothing)
            *at = std::move(*m_removed);
        else
            target.children.insert(at, std::move(*m_removed));
        m_removed.reset();
    });
}

} // namespace yalta::editor::commands
