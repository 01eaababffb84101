#pragma once

#include "exec/node_status.h"
#include "lang/plan_node.h"

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace yalta::exec::detail {

// The statuses of a run's nodes by node id (semantics.md §7). The main plan's nodes sit
// in an array in term order: a node's place is its index, which a runner carries, so a
// status change hashes no string. The nodes of composite bodies (their ids prefixed) sit
// in a table by id; so does every node once the plan's term was edited or restored from
// a checkpoint (their places then no longer hold), which keepById() switches to.
class StatusTable {
public:
    static constexpr int kNoPlace = -1;

    // The main plan's term, before the run: one walk, three arrays.
    void index(const lang::Node &plan);

    // The place of `child`, the index-th child of the node at `place`; kNoPlace when the
    // node has none or places no longer hold. `hint` remembers the last child asked for,
    // so that a sequence's children cost one step each.
    struct ChildHint {
        std::size_t index = 0;
        int place = kNoPlace;
    };
    int childPlace(int place, std::size_t index, ChildHint &hint) const;

    // True if the status changed.
    bool set(int place, const std::string &id, NodeStatus status);
    NodeStatus get(const std::string &id) const;

    // From now on, every status by its id (before the plan's term changes).
    void keepById();
    bool byPlace() const { return m_byPlace; }
    // Every status set, by id (a checkpoint's), and a restored run's.
    std::map<std::string, NodeStatus> all() const;
    std::unordered_map<std::string, NodeStatus> &byId() { return m_byId; }

private:
    static constexpr std::uint8_t kUnset = 0xFF;

    int placeOf(const std::string &id) const;
    // Visits the plan's nodes in term order with their places.
    template<typename Visit>
    static void walk(const lang::Node &plan, Visit visit);

    bool m_byPlace = false;
    std::vector<std::uint8_t> m_status; // by place: a NodeStatus, or kUnset
    std::vector<std::uint32_t> m_sizes; // by place: nodes in the subtree, itself included
    std::unordered_map<std::string, NodeStatus> m_byId;
    // Built at the first look-up by id (views the plan's node ids, which hold as long as
    // places do).
    mutable std::unordered_map<std::string_view, int> m_placeOfId;
    const lang::Node *m_plan = nullptr; // the term indexed, while places hold
};

} // namespace yalta::exec::detail
