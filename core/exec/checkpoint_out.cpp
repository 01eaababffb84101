#include "exec/checkpoint_out.h"

#include "exec/sexpr_codec.h"

namespace yalta::exec {

void CheckpointOut::attribute(const std::string &id, lang::SExpr attribute) {
    auto [it, fresh] = m_nodeIndex.try_emplace(id, m_nodes.size());
    if (fresh)
        m_nodes.push_back(formExpr("node", {stringExpr(id)}));
    m_nodes[it->second].items.push_back(std::move(attribute));
}

std::vector<lang::SExpr> CheckpointOut::items() && {
    std::vector<lang::SExpr> all = std::move(m_nodes);
    for (lang::SExpr &g : m_graphs)
        all.push_back(std::move(g));
    return all;
}

} // namespace yalta::exec
