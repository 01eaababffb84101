#pragma once

#include "exec/node_status.h"
#include "util/observer_list.h"

namespace yalta::exec {

// Several interpreter observers behind one: it forwards every report to the observers
// subscribed to it, each until its handle goes. The interpreter keeps one; the
// controller keeps one for the statuses of all its plans.
class InterpreterObservers : public InterpreterObserver {
public:
    [[nodiscard]] Subscription subscribe(InterpreterObserver &observer) {
        return m_list.subscribe(observer);
    }

    void statusChanged(const std::string &nodeId, NodeStatus status) override {
        m_list.notify([&](InterpreterObserver &o) { o.statusChanged(nodeId, status); });
    }
    void loopIteration(const std::string &nodeId, int iteration) override {
        m_list.notify([&](InterpreterObserver &o) { o.loopIteration(nodeId, iteration); });
    }
    void signalEmitted(const Signal &signal) override {
        m_list.notify([&](InterpreterObserver &o) { o.signalEmitted(signal); });
    }

private:
    ObserverList<InterpreterObserver> m_list;
};

} // namespace yalta::exec
