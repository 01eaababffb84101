#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

namespace yalta::lang {

// A table from names to values for the checker: open addressing over a vector of slots,
// the entries themselves in insertion (file) order. A plan of a million instances fills
// it with two allocations instead of a million nodes, and walking it gives the entries in
// the order they were declared. Iterators and pointers into it stay valid until the next
// insertion; the checker fills each table before it looks anything up.
template<class Value>
class NameTable {
public:
    using Item = std::pair<std::string_view, Value>;
    using iterator = typename std::vector<Item>::iterator;
    using const_iterator = typename std::vector<Item>::const_iterator;

    void reserve(std::size_t count) {
        m_items.reserve(count);
        if (count * 2 > m_slots.size())
            rehash(slotsFor(count));
    }

    std::pair<iterator, bool> try_emplace(std::string_view key, Value value) {
        if ((m_items.size() + 1) * 2 > m_slots.size())
            rehash(slotsFor(m_items.size() + 1));
        std::size_t hash = hashOf(key);
        std::size_t slot = probe(key, hash);
        if (m_slots[slot].index != kEmpty)
            return {m_items.begin() + m_slots[slot].index, false};
        m_slots[slot] = {static_cast<std::uint32_t>(m_items.size()), tagOf(hash)};
        m_items.emplace_back(key, std::move(value));
        return {m_items.end() - 1, true};
    }

    iterator find(std::string_view key) {
        if (m_slots.empty())
            return m_items.end();
        std::size_t slot = probe(key, hashOf(key));
        return m_slots[slot].index == kEmpty ? m_items.end()
                                             : m_items.begin() + m_slots[slot].index;
    }

    const_iterator find(std::string_view key) const {
        if (m_slots.empty())
            return m_items.end();
        std::size_t slot = probe(key, hashOf(key));
        return m_slots[slot].index == kEmpty ? m_items.end()
                                             : m_items.begin() + m_slots[slot].index;
    }

    std::size_t count(std::string_view key) const { return find(key) == end() ? 0 : 1; }
    iterator begin() { return m_items.begin(); }
    iterator end() { return m_items.end(); }
    const_iterator begin() const { return m_items.begin(); }
    const_iterator end() const { return m_items.end(); }
    std::size_t size() const { return m_items.size(); }

private:
    static constexpr std::uint32_t kEmpty = UINT32_MAX;

    // A slot keeps high bits of its key's hash: most probes that miss are told apart
    // there, without reading the key itself from memory far away.
    struct Slot {
        std::uint32_t index = kEmpty;
        std::uint32_t tag = 0;
    };

    static std::size_t hashOf(std::string_view key) { return std::hash<std::string_view>{}(key); }
    static std::uint32_t tagOf(std::size_t hash) { return static_cast<std::uint32_t>(hash >> 32); }

    static std::size_t slotsFor(std::size_t count) {
        std::size_t slotCount = 16;
        while (slotCount < count * 2)
            slotCount *= 2;
        return slotCount;
    }

    // The slot holding key, or the empty slot where it would go.
    std::size_t probe(std::string_view key, std::size_t hash) const {
        std::size_t mask = m_slots.size() - 1;
        std::uint32_t tag = tagOf(hash);
        for (std::size_t slot = hash & mask;; slot = (slot + 1) & mask) {
            const Slot &s = m_slots[slot];
            if (s.index == kEmpty || (s.tag == tag && m_items[s.index].first == key))
                return slot;
        }
    }

    void rehash(std::size_t slotCount) {
        m_slots.assign(slotCount, Slot{});
        for (std::size_t i = 0; i < m_items.size(); ++i) {
            std::size_t hash = hashOf(m_items[i].first);
            m_slots[probe(m_items[i].first, hash)] = {static_cast<std::uint32_t>(i), tagOf(hash)};
        }
    }

    std::vector<Slot> m_slots;
    std::vector<Item> m_items;
};

} // namespace yalta::lang
