#include "exec/action_table.h"

#include <functional>

namespace yalta::exec::detail {

namespace {

std::uint32_t hashOf(std::string_view name) {
    return static_cast<std::uint32_t>(std::hash<std::string_view>{}(name));
}

} // namespace

ActionTable::ActionTable(const std::vector<lang::ActionDecl> &actions, const ClassIndex &classes) {
    std::size_t capacity = 8;
    while (capacity < 2 * actions.size())
        capacity *= 2;
    m_slots.resize(capacity);
    m_resolved.reserve(actions.size());
    std::size_t mask = capacity - 1;
    for (const lang::ActionDecl &action : actions) {
        std::uint32_t hash = hashOf(action.name.text);
        std::size_t at = hash & mask;
        bool known = false;
        for (; m_slots[at].entry != 0; at = (at + 1) & mask) {
            const Slot &slot = m_slots[at];
            if (slot.hash == hash
                && m_resolved[slot.entry - 1].decl->name.text == action.name.text) {
                known = true;
                break;
            }
        }
        if (known)
            continue;
        auto cls = classes.find(action.className.text);
        m_resolved.push_back({&action, cls == classes.end() ? nullptr : cls->second});
        m_slots[at] = {hash, static_cast<std::uint32_t>(m_resolved.size())};
    }
}

const ResolvedAction *ActionTable::find(std::string_view name) const {
    if (m_slots.empty())
        return nullptr;
    std::uint32_t hash = hashOf(name);
    std::size_t mask = m_slots.size() - 1;
    for (std::size_t at = hash & mask; m_slots[at].entry != 0; at = (at + 1) & mask) {
        const Slot &slot = m_slots[at];
        const ResolvedAction &resolved = m_resolved[slot.entry - 1];
        if (slot.hash == hash && resolved.decl->name.text == name)
            return &resolved;
    }
    return nullptr;
}

} // namespace yalta::exec::detail
