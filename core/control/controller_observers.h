#pragma once

#include "control/controller_observer.h"
#include "util/observer_list.h"

namespace yalta::control {

// Several controller observers behind one (a trace writer, the monitor, a test's
// recorder): every report goes to each observer subscribed, until its handle goes.
class ControllerObservers : public ControllerObserver {
public:
    [[nodiscard]] Subscription subscribe(ControllerObserver &observer) {
        return m_list.subscribe(observer);
    }

    void reaction(long long step,
                  double time,
                  const std::vector<exec::Signal> &inputs,
                  const exec::Reaction &reaction) override {
        m_list.notify([&](ControllerObserver &o) { o.reaction(step, time, inputs, reaction); });
    }
    void backupReaction(const std::string &backup,
                        long long step,
                        double time,
                        const std::vector<exec::Signal> &inputs,
                        const exec::Reaction &reaction) override {
        m_list.notify(
            [&](ControllerObserver &o) { o.backupReaction(backup, step, time, inputs, reaction); });
    }
    void kbChanged(const kb::Change &change) override {
        m_list.notify([&](ControllerObserver &o) { o.kbChanged(change); });
    }
    void ruleFired(const kb::RuleFiring &firing) override {
        m_list.notify([&](ControllerObserver &o) { o.ruleFired(firing); });
    }
    void robot(double time,
               const std::string &action,
               const std::string &what,
               const std::string &reason) override {
        m_list.notify([&](ControllerObserver &o) { o.robot(time, action, what, reason); });
    }
    void alarm(double time,
               const std::string &action,
               const std::string &cause,
               const std::string &reason) override {
        m_list.notify([&](ControllerObserver &o) { o.alarm(time, action, cause, reason); });
    }
    void operatorInput(double time, const exec::Signal &input) override {
        m_list.notify([&](ControllerObserver &o) { o.operatorInput(time, input); });
    }
    void operatorEdit(double time, const std::string &what) override {
        m_list.notify([&](ControllerObserver &o) { o.operatorEdit(time, what); });
    }

private:
    ObserverList<ControllerObserver> m_list;
};

} // namespace yalta::control
