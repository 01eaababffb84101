#include "exec/checkpoint_in.h"

#include "exec/sexpr_codec.h"

namespace yalta::exec {

using lang::SExpr;

namespace {

Status failed(const SExpr &at, const std::string &message) {
    return Status::failure(placeOf(at) + message);
}

// The strings of a form's items after the head.
Status namesOf(const SExpr &form, std::vector<std::string> &out) {
    for (std::size_t i = 1; i < form.items.size(); ++i) {
        Result<std::string> text = atomText(form.items[i], "a name");
        if (!text)
            return Status::failure(text.error());
        out.push_back(text.value());
    }
    return succeeded();
}

// (ID VALUE) pairs after the head, the value read by `value`.
template<class T, class Read>
Status pairsOf(const SExpr &form, std::vector<std::pair<std::string, T>> &out, Read value) {
    for (std::size_t i = 1; i < form.items.size(); ++i) {
        const SExpr &pair = form.items[i];
        if (pair.kind != SExpr::Kind::List || pair.items.size() != 2)
            return failed(pair, "expected (ID VALUE)");
        Result<std::string> id = atomText(pair.items[0], "a node id");
        if (!id)
            return Status::failure(id.error());
        std::optional<T> v = value(pair.items[1]);
        if (!v)
            return failed(pair.items[1], "unexpected value here");
        out.emplace_back(id.value(), *v);
    }
    return succeeded();
}

} // namespace

Result<CheckpointIn> CheckpointIn::read(const lang::Checkpoint &checkpoint) {
    CheckpointIn in;
    bool sawStep = false;
    for (const SExpr &item : checkpoint.items) {
        sawStep = sawStep || isForm(item, "step");
        Status status = in.readItem(item);
        if (!status)
            return Result<CheckpointIn>::failure(status.error());
    }
    if (!sawStep)
        return Result<CheckpointIn>::failure(std::to_string(checkpoint.pos.line) + ":"
                                             + std::to_string(checkpoint.pos.column)
                                             + ": the checkpoint has no (step N)");
    return Result<CheckpointIn>::success(std::move(in));
}

Status CheckpointIn::readItem(const SExpr &item) {
    if (item.kind != SExpr::Kind::List || item.items.empty()
        || item.items.front().kind != SExpr::Kind::Symbol)
        return failed(item, "expected a (NAME ...) form in the checkpoint");
    const std::string &head = item.items.front().text;
    auto single = [&](const char *what) -> Result<long long> {
        if (item.items.size() != 2)
            return Result<long long>::failure(placeOf(item) + "expected (" + head + " N)");
        return integerOf(item.items[1], what);
    };
    if (head == "step" || head == "ask-order") {
        Result<long long> n = single(head == "step" ? "a step number" : "an ask order");
        if (!n)
            return Status::failure(n.error());
        if (n.value() < 0)
            return failed(item.items[1], "expected a number 0 or more");
        (head == "step" ? m_step : m_askOrder) = n.value();
        return succeeded();
    }
    if (head == "completed") {
        m_completed = true;
        return succeeded();
    }
    if (head == "ids")
        return namesOf(item, m_ids);
    if (head == "gamma")
        return namesOf(item, m_planGamma);
    if (head == "status")
        return pairsOf<NodeStatus>(
            item, m_statuses, [](const SExpr &v) -> std::optional<NodeStatus> {
                return v.kind == SExpr::Kind::Symbol ? statusFromName(v.text) : std::nullopt;
            });
    if (head == "loops")
        return pairsOf<int>(item, m_loops, [](const SExpr &v) -> std::optional<int> {
            Result<long long> n = integerOf(v, "a count");
            if (!n || n.value() < 0 || n.value() > 2'000'000'000)
                return std::nullopt;
            return static_cast<int>(n.value());
        });
    if (head == "node") {
        if (item.items.size() < 2)
            return failed(item, "expected (node ID ...)");
        Result<std::string> id = atomText(item.items[1], "a node id");
        if (!id)
            return Status::failure(id.error());
        if (!m_nodes.emplace(id.value(), &item).second)
            return failed(item, "node " + id.value() + " appears twice in the checkpoint");
        return succeeded();
    }
    if (head == "graph")
        return readGraph(item);
    if (head == "time" || head == "script" || head == "controller")
        return succeeded(); // the run's, not the interpreter's
    return failed(item, "unknown checkpoint item '" + head + "'");
}

Status CheckpointIn::readGraph(const SExpr &item) {
    if (item.items.size() < 2)
        return failed(item, "expected (graph PAR-ID ...)");
    Result<std::string> id = atomText(item.items[1], "a par's node id");
    if (!id)
        return Status::failure(id.error());
    Graph graph;
    std::unordered_map<std::string_view, int> index;
    auto vertexOf = [&](const SExpr &name, int &out) -> Status {
        auto it = name.kind == SExpr::Kind::List ? index.end() : index.find(name.text);
        if (it == index.end())
            return failed(name, "not a vertex of this graph");
        out = it->second;
        return succeeded();
    };
    for (std::size_t i = 2; i < item.items.size(); ++i) {
        const SExpr &part = item.items[i];
        if (isForm(part, "vertices")) {
            for (std::size_t k = 1; k < part.items.size(); ++k) {
                const SExpr &name = part.items[k];
                if (name.kind != SExpr::Kind::Symbol && name.kind != SExpr::Kind::String)
                    return failed(name, "expected an action name");
                if (!index.emplace(name.text, static_cast<int>(graph.vertices.size())).second)
                    return failed(name, "vertex '" + name.text + "' appears twice");
                graph.vertices.push_back(name.text);
            }
        } else if (isForm(part, "edges") || isForm(part, "with")) {
            auto &pairs = isForm(part, "edges") ? graph.edges : graph.withPairs;
            for (std::size_t k = 1; k < part.items.size(); ++k) {
                const SExpr &pair = part.items[k];
                if (pair.kind != SExpr::Kind::List || pair.items.size() != 2)
                    return failed(pair, "expected (A B)");
                int a = 0;
                int b = 0;
                Status sa = vertexOf(pair.items[0], a);
                if (!sa)
                    return sa;
                Status sb = vertexOf(pair.items[1], b);
                if (!sb)
                    return sb;
                pairs.emplace_back(a, b);
            }
        } else if (isForm(part, "delayed") || isForm(part, "gamma")) {
            Status s = namesOf(part, isForm(part, "delayed") ? graph.delayed : graph.gamma);
            if (!s)
                return s;
        } else {
            return failed(part, "expected (vertices ...), (edges ...), (with ...), (delayed ...) "
                                "or (gamma ...)");
        }
    }
    if (!m_graphs.emplace(id.value(), std::move(graph)).second)
        return failed(item, "the graph of par " + id.value() + " appears twice");
    return succeeded();
}

const SExpr *CheckpointIn::attribute(const std::string &id, std::string_view head) const {
    auto it = m_nodes.find(id);
    if (it == m_nodes.end())
        return nullptr;
    for (std::size_t i = 2; i < it->second->items.size(); ++i) {
        const SExpr &a = it->second->items[i];
        if (a.kind == SExpr::Kind::List && !a.items.empty()
            && a.items.front().kind == SExpr::Kind::Symbol && a.items.front().text == head)
            return &a;
    }
    return nullptr;
}

std::optional<long long> CheckpointIn::integerAttribute(const std::string &id,
                                                        std::string_view head) {
    const SExpr *a = attribute(id, head);
    if (!a)
        return std::nullopt;
    Result<long long> n =
        a->items.size() == 2
            ? integerOf(a->items[1], "an integer")
            : Result<long long>::failure(placeOf(*a) + "expected (" + std::string(head) + " N)");
    if (!n) {
        fail(n.error());
        return std::nullopt;
    }
    return n.value();
}

const CheckpointIn::Graph *CheckpointIn::graph(const std::string &id) const {
    auto it = m_graphs.find(id);
    return it == m_graphs.end() ? nullptr : &it->second;
}

} // namespace yalta::exec
