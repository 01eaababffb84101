#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace yalta::gen {

// A small seeded random source (splitmix64): the same seed gives the same plans on every
// platform, which the standard distributions do not promise.
class Random {
public:
    explicit Random(std::uint64_t seed)
        : m_state(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}

    std::uint64_t next() {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // An integer in [lo, hi].
    int range(int lo, int hi) { return lo + static_cast<int>(next() % (hi - lo + 1)); }
    // True with probability percent / 100.
    bool chance(int percent) { return range(1, 100) <= percent; }
    template<class T>
    const T &pick(const std::vector<T> &items) {
        return items[static_cast<std::size_t>(range(0, static_cast<int>(items.size()) - 1))];
    }

private:
    std::uint64_t m_state;
};

} // namespace yalta::gen
