#pragma once

#include "util/subscription.h"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace yalta {

// The observers of one subject, in the order they subscribed. subscribe() returns the
// handle that ends the subscription. An observer may subscribe or end a subscription from
// inside a notification: one that ends is skipped from then on, one that subscribes hears
// the next notification. The list lives behind a shared pointer so that a handle which
// outlives its subject ends nothing.
template<class Observer>
class ObserverList {
public:
    ObserverList()
        : m_state(std::make_shared<State>()) {}
    ObserverList(const ObserverList &) = delete;
    ObserverList &operator=(const ObserverList &) = delete;

    [[nodiscard]] Subscription subscribe(Observer &observer) {
        m_state->observers.push_back(&observer);
        std::weak_ptr<State> weak = m_state;
        Observer *subscribed = &observer;
        return Subscription([weak, subscribed] {
            if (std::shared_ptr<State> state = weak.lock())
                state->remove(subscribed);
        });
    }

    bool empty() const { return m_state->observers.empty(); }

    // Calls notify(observer) for each observer subscribed when the notification starts.
    template<class Notify>
    void notify(Notify &&notify) const {
        State &state = *m_state;
        const std::size_t count = state.observers.size();
        ++state.depth;
        for (std::size_t i = 0; i < count; ++i)
            if (Observer *observer = state.observers[i])
                notify(*observer);
        if (--state.depth == 0 && state.removed) {
            std::erase(state.observers, nullptr);
            state.removed = false;
        }
    }

private:
    struct State {
        std::vector<Observer *> observers;
        int depth = 0;        // notifications under way
        bool removed = false; // a slot was emptied during one

        void remove(Observer *observer) {
            auto it = std::find(observers.begin(), observers.end(), observer);
            if (it == observers.end())
                return;
            if (depth > 0) {
                *it = nullptr; // the loop in notify() still indexes this vector
                removed = true;
            } else {
                observers.erase(it);
            }
        }
    };
    std::shared_ptr<State> m_state;
};

} // namespace yalta
