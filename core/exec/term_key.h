#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace yalta::exec::detail {

// A runner's place in term order: the indices of the sub-terms leading to it from the
// root (depth first, branches left to right). The agenda and the delivery of inputs
// follow it (semantics.md §3). Plans nest a few levels deep, so the slots sit inline and
// a runner's key costs no allocation; a deeper key moves them to the heap.
class TermKey {
public:
    void push_back(std::uint32_t slot) {
        if (m_size < kInline) {
            m_inline[m_size++] = slot;
            return;
        }
        if (m_size == kInline)
            m_heap.assign(m_inline.begin(), m_inline.end());
        m_heap.push_back(slot);
        ++m_size;
    }
    std::size_t size() const { return m_size; }
    const std::uint32_t *begin() const {
        return m_size <= kInline ? m_inline.data() : m_heap.data();
    }
    const std::uint32_t *end() const { return begin() + m_size; }

    friend bool operator<(const TermKey &a, const TermKey &b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
    }
    friend bool operator==(const TermKey &a, const TermKey &b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }

private:
    static constexpr std::uint32_t kInline = 7;
    std::uint32_t m_size = 0;
    std::array<std::uint32_t, kInline> m_inline{};
    std::vector<std::uint32_t> m_heap; // every slot, once the key is deeper than kInline
};

} // namespace yalta::exec::detail
