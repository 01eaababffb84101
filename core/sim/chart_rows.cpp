#include "sim/chart_rows.h"

#include <algorithm>
#include <map>

namespace yalta::sim {

namespace {

// The par branch each instance of the plan's term runs in: "par 0.0, branch 2".
void collectBranches(const lang::Node &node,
                     const std::string &label,
                     std::map<std::string, std::string> &into) {
    if (node.kind == lang::NodeKind::Act)
        into.emplace(node.name.text, label);
    for (std::size_t i = 0; i < node.children.size(); ++i)
        collectBranches(node.children[i],
                        node.kind == lang::NodeKind::Par
                            ? "par " + node.id + ", branch " + std::to_string(i + 1)
                            : label,
                        into);
}

struct Group {
    std::string label;
    std::vector<std::size_t> rows; // into the action rows, in order of first start
};

} // namespace

std::vector<ChartRow> chartRows(const lang::Program &program, const SimulationResult &result) {
    std::map<std::string, std::string> branchOf;
    if (program.plan)
        collectBranches(program.plan->body, "plan", branchOf);

    std::vector<ChartRow> actions;
    std::map<std::string, std::size_t> rowOf;
    std::vector<Group> groups;
    auto rowFor = [&](const std::string &path) -> ChartRow & {
        auto known = rowOf.find(path);
        if (known != rowOf.end())
            return actions[known->second];
        std::string top = path.substr(0, path.find('.'));
        std::string label = branchOf.count(top) ? branchOf[top] : "plan";
        auto group = std::find_if(groups.begin(), groups.end(),
                                  [&](const Group &g) { return g.label == label; });
        if (group == groups.end())
            group = groups.insert(groups.end(), Group{label, {}});
        group->rows.push_back(actions.size());
        rowOf[path] = actions.size();
        ChartRow row;
        row.label = path;
        row.depth = static_cast<int>(std::count(path.begin(), path.end(), '.'));
        actions.push_back(std::move(row));
        return actions.back();
    };
    // Failures are merged in time order with the starts, so a row appears where its
    // action first did something.
    std::size_t f = 0;
    for (const ActionInterval &a : result.actions) {
        for (; f < result.failures.size() && result.failures[f].time < a.start; ++f)
            rowFor(result.failures[f].action).failures.push_back(result.failures[f].time);
        ChartRow &row = rowFor(a.name);
        row.bars.push_back({a.start, a.end});
        row.unfinished = row.unfinished || !a.ended;
    }
    for (; f < result.failures.size(); ++f)
        rowFor(result.failures[f].action).failures.push_back(result.failures[f].time);

    std::vector<ChartRow> rows;
    for (const Group &g : groups) {
        ChartRow header;
        header.kind = ChartRow::Kind::Group;
        header.label = g.label;
        rows.push_back(std::move(header));
        for (std::size_t i : g.rows)
            rows.push_back(std::move(actions[i]));
    }
    if (!result.facts.empty()) {
        ChartRow header;
        header.kind = ChartRow::Kind::Group;
        header.label = "facts";
        rows.push_back(std::move(header));
    }
    for (const FactTimeline &fact : result.facts) {
        ChartRow row;
        row.kind = ChartRow::Kind::Fact;
        row.label = kb::factText(fact.fact);
        row.bars = fact.spans;
        rows.push_back(std::move(row));
    }
    return rows;
}

} // namespace yalta::sim
