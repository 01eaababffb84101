#include "cli/dot_writer.h"

#include "lang/sync_graph.h"

#include <set>
#include <utility>

namespace yalta::cli {

namespace {

std::string quoted(const std::string &text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + '"';
}

class DotWriter {
public:
    explicit DotWriter(const lang::Program &program)
        : m_program(program) {}

    std::string run() {
        std::string title = m_program.plan ? m_program.plan->name.text : "plan";
        m_out = "digraph " + quoted(title) + " {\n  compound=true;\n  node [shape=box];\n";
        if (m_program.plan)
            walk(m_program.plan->body, nullptr, "plan");
        for (const lang::ClassDecl &cls : m_program.classes)
            if (cls.body)
                walk(*cls.body, &cls, "class " + cls.name.text);
        m_out += "}\n";
        return std::move(m_out);
    }

private:
    void walk(const lang::Node &node, const lang::ClassDecl *owner, const std::string &scope) {
        if (node.kind == lang::NodeKind::Par)
            par(node, owner, scope);
        for (const lang::Node &child : node.children)
            walk(child, owner, scope);
    }

    void par(const lang::Node &node, const lang::ClassDecl *owner, const std::string &scope) {
        lang::SyncGraph graph =
            lang::SyncGraph::build(node, lang::syncRulesOf(m_program, node, owner));
        std::string prefix = scope + " " + node.id + "/";
        m_out += "  subgraph " + quoted("cluster " + scope + " " + node.id) + " {\n";
        m_out += "    label="
                 + quoted(scope + ": par " + node.name.text + " (node " + node.id + ", line "
                          + std::to_string(node.pos.line) + ")")
                 + ";\n";
        for (std::size_t v = 0; v < graph.size(); ++v) {
            const std::string &name = graph.name(static_cast<int>(v));
            m_out += "    " + quoted(prefix + name) + " [label=" + quoted(name) + "];\n";
        }
        std::set<std::pair<int, int>> drawn;
        const auto &edges = graph.edges();
        for (std::size_t e = 0; e < edges.size(); ++e) {
            if (!drawn.insert(edges[e]).second)
                continue;
            m_out += "    " + quoted(prefix + graph.name(edges[e].first)) + " -> "
                     + quoted(prefix + graph.name(edges[e].second));
            m_out += e < graph.sequenceEdgeCount() ? ";\n" : " [style=dashed, label=\"before\"];\n";
        }
        for (const lang::SyncGraph::WithPair &pair : graph.withPairs())
            m_out += "    " + quoted(prefix + graph.name(pair.first)) + " -> "
                     + quoted(prefix + graph.name(pair.second))
                     + " [dir=none, color=\"black:invis:black\", label=\"with\"];\n";
        m_out += "  }\n";
    }

    const lang::Program &m_program;
    std::string m_out;
};

} // namespace

std::string writeSyncGraphsDot(const lang::Program &program) {
    return DotWriter(program).run();
}

} // namespace yalta::cli
