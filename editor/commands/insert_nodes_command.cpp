#include "editor/commands/insert_nodes_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

namespace {

void appendFlattened(std::vector<lang::Node> &out, lang::Node node) {
    if (node.kind != lang::NodeKind::Seq) {
        out.push_back(std::move(node));
        return;
    }
    for (lang::Node &child : node.children)
        appendFlattened(out, std::move(child));
}

} // namespace

InsertNodesCommand::InsertNodesCommand(PlanDocument *document,
                                       std::string seqId,
                                       std::size_t index,
                                       std::vector<lang::Node> nodes)
    : PlanCommand(document, QCoreApplication::translate("commands", "Insert"))
    , m_seqId(std::move(seqId))
    , m_index(index) {
    for (lang::Node &node : nodes)
        appendFlattened(m_nodes, std::move(node));
}

void InsertNodesCommand::redo() {
    const lang::Node *seq = node(m_seqId);
    if (!applies(seq && seq->kind == lang::NodeKind::Seq && m_index <= seq->children.size()
                 && !m_nodes.empty()))
        return;
    editTerm(m_seqId, [this](lang::Node &target) {
        const auto at = target.children.begin() + static_cast<std::ptrdiff_t>(m_index);
        target.children.insert(at, m_nodes.begin(), m_nodes.end());
    });
}

void InsertNodesCommand::undo() {
    editTerm(m_seqId, [this](lang::Node &target) {
        const auto at = target.children.begin() + static_cast<std::ptrdiff_t>(m_index);
        target.children.erase(at, at + static_cast<std::ptrdiff_t>(m_nodes.size()));
    });
}

} // namespace yalta::editor::commands
