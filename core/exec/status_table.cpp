#include "exec/status_table.h"

#include <utility>

namespace yalta::exec::detail {

template<typename Visit>
void StatusTable::walk(const lang::Node &plan, Visit visit) {
    // Depth first, children left to right, without recursion (a plan may nest deeply).
    std::vector<const lang::Node *> todo{&plan};
    int place = 0;
    while (!todo.empty()) {
        const lang::Node *node = todo.back();
        todo.pop_back();
        visit(*node, place++);
        for (auto child = node->children.rbegin(); child != node->children.rend(); ++child)
            todo.push_back(&*child);
    }
}

void StatusTable::index(const lang::Node &plan) {
    m_plan = &plan;
    std::vector<int> parents;
    std::vector<std::pair<const lang::Node *, int>> todo{{&plan, -1}};
    while (!todo.empty()) {
        auto [node, parent] = todo.back();
        todo.pop_back();
        int place = static_cast<int>(parents.size());
        parents.push_back(parent);
        for (auto child = node->children.rbegin(); child != node->children.rend(); ++child)
            todo.emplace_back(&*child, place);
    }
    m_sizes.assign(parents.size(), 1);
    for (std::size_t place = parents.size(); place-- > 1;)
        m_sizes[static_cast<std::size_t>(parents[place])] += m_sizes[place];
    m_status.assign(parents.size(), kUnset);
    m_placeOfId.clear();
    m_byPlace = true;
}

int StatusTable::childPlace(int place, std::size_t index, ChildHint &hint) const {
    if (!m_byPlace || place == kNoPlace)
        return kNoPlace;
    if (hint.place == kNoPlace || index < hint.index) {
        hint.index = 0;
        hint.place = place + 1;
    }
    for (; hint.index < index; ++hint.index)
        hint.place += static_cast<int>(m_sizes[static_cast<std::size_t>(hint.place)]);
    return hint.place;
}

int StatusTable::placeOf(const std::string &id) const {
    if (!m_byPlace)
        return kNoPlace;
    if (m_placeOfId.empty() && m_plan) {
        m_placeOfId.reserve(m_status.size());
        walk(*m_plan,
             [&](const lang::Node &node, int place) { m_placeOfId.emplace(node.id, place); });
    }
    auto it = m_placeOfId.find(id);
    return it == m_placeOfId.end() ? kNoPlace : it->second;
}

bool StatusTable::set(int place, const std::string &id, NodeStatus status) {
    if (m_byPlace && place == kNoPlace)
        place = placeOf(id);
    if (m_byPlace && place != kNoPlace) {
        std::uint8_t &slot = m_status[static_cast<std::size_t>(place)];
        if (slot == static_cast<std::uint8_t>(status))
            return false;
        slot = static_cast<std::uint8_t>(status);
        return true;
    }
    auto [it, fresh] = m_byId.try_emplace(id, status);
    if (!fresh && it->second == status)
        return false;
    it->second = status;
    return true;
}

NodeStatus StatusTable::get(const std::string &id) const {
    int place = placeOf(id);
    if (place != kNoPlace) {
        std::uint8_t slot = m_status[static_cast<std::size_t>(place)];
        return slot == kUnset ? NodeStatus::Pending : static_cast<NodeStatus>(slot);
    }
    auto it = m_byId.find(id);
    return it == m_byId.end() ? NodeStatus::Pending : it->second;
}

void StatusTable::keepById() {
    if (!m_byPlace)
        return;
    walk(*m_plan, [&](const lang::Node &node, int place) {
        std::uint8_t slot = m_status[static_cast<std::size_t>(place)];
        if (slot != kUnset)
            m_byId[node.id] = static_cast<NodeStatus>(slot);
    });
    m_byPlace = false;
    m_status = {};
    m_sizes = {};
    m_placeOfId = {};
    m_plan = nullptr;
}

std::map<std::string, NodeStatus> StatusTable::all() const {
    std::map<std::string, NodeStatus> out(m_byId.begin(), m_byId.end());
    if (m_byPlace)
        walk(*m_plan, [&](const lang::Node &node, int place) {
            std::uint8_t slot = m_status[static_cast<std::size_t>(place)];
            if (slot != kUnset)
                out[node.id] = static_cast<NodeStatus>(slot);
        });
    return out;
}

} // namespace yalta::exec::detail
