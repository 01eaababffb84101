#pragma once

#include "lang/program.h"

#include <cstdint>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace yalta::exec::detail {

// An action instance and its class, resolved once per run.
struct ResolvedAction {
    const lang::ActionDecl *decl = nullptr;
    const lang::ClassDecl *cls = nullptr;
};

// The action instances of a plan (or of a class body) by name, for the runners to find
// their declarations. Built at every run's start, so it is made for building: two
// allocations whatever the plan's size, an open-addressed index of hashes into the
// declarations, and the names compared only on a hash match. The first declaration of a
// name wins (the checker refuses a second one; the interpreter trusts the program).
class ActionTable {
public:
    using ClassIndex = std::unordered_map<std::string_view, const lang::ClassDecl *>;

    ActionTable() = default;
    ActionTable(const std::vector<lang::ActionDecl> &actions, const ClassIndex &classes);

    // Null when no action has that name.
    const ResolvedAction *find(std::string_view name) const;
    // An action's index among the table's (0 to size() - 1), for arrays beside it.
    std::size_t indexOf(const ResolvedAction *action) const {
        return static_cast<std::size_t>(action - m_resolved.data());
    }
    std::size_t size() const { return m_resolved.size(); }

private:
    struct Slot {
        std::uint32_t hash = 0;
        std::uint32_t entry = 0; // 1 + the index in m_resolved; 0 for an empty slot
    };

    std::vector<Slot> m_slots; // a power of two, at most half full
    std::vector<ResolvedAction> m_resolved;
};

} // namespace yalta::exec::detail
