#pragma once

#include <functional>
#include <utility>

namespace yalta {

// The handle of an observer's subscription: the observer is removed when the handle goes
// (destroyed, reset or assigned over). Move-only. A handle that outlives what it
// subscribed to is harmless: ending it then does nothing.
class Subscription {
public:
    Subscription() = default;
    explicit Subscription(std::function<void()> end)
        : m_end(std::move(end)) {}
    ~Subscription() { reset(); }
    Subscription(Subscription &&other) noexcept
        : m_end(std::exchange(other.m_end, {})) {}
    Subscription &operator=(Subscription &&other) noexcept {
        if (this != &other) {
            reset();
            m_end = std::exchange(other.m_end, {});
        }
        return *this;
    }
    Subscription(const Subscription &) = delete;
    Subscription &operator=(const Subscription &) = delete;

    // Ends the subscription now.
    void reset() {
        if (m_end)
            std::exchange(m_end, {})();
    }
    bool active() const { return static_cast<bool>(m_end); }

private:
    std::function<void()> m_end;
};

} // namespace yalta
