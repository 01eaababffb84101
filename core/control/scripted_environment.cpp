#include "control/scripted_environment.h"

namespace yalta::control {

ScriptedEnvironment::ScriptedEnvironment(EnvironmentScript script)
    : m_script(std::move(script))
    , m_uses(m_script.rules.size(), 0) {
    for (const ScriptRule &rule : m_script.rules) {
        if (!rule.isAt)
            continue;
        for (const ScriptSignal &signal : rule.send) {
            // `at` rules send literal signals (the parser refuses $N there).
            Result<exec::Signal> s = instantiate(signal, exec::Signal{});
            if (s)
                schedule(rule.delay, s.value());
        }
    }
}

void ScriptedEnvironment::schedule(double time, exec::Signal signal) {
    m_queue.emplace(std::make_pair(time, m_order++), std::move(signal));
}

Status ScriptedEnvironment::respond(const std::vector<exec::Signal> &outputs, double now) {
    for (const exec::Signal &output : outputs) {
        for (std::size_t r = 0; r < m_script.rules.size(); ++r) {
            const ScriptRule &rule = m_script.rules[r];
            if (rule.isAt || (rule.times && m_uses[r] >= *rule.times)
                || !matches(rule.pattern, output))
                continue;
            ++m_uses[r];
            for (const ScriptSignal &signal : rule.send) {
                Result<exec::Signal> input = instantiate(signal, output);
                if (!input)
                    return Status::failure(input.error());
                schedule(now + rule.delay, input.value());
            }
            break;
        }
    }
    return succeeded();
}

bool ScriptedEnvironment::hasDue(double now) const {
    return !m_queue.empty() && m_queue.begin()->first.first <= now;
}

std::optional<double> ScriptedEnvironment::nextTime() const {
    if (m_queue.empty())
        return std::nullopt;
    return m_queue.begin()->first.first;
}

std::vector<exec::Signal> ScriptedEnvironment::takeDue(double now) {
    std::vector<exec::Signal> due;
    while (!m_queue.empty() && m_queue.begin()->first.first <= now) {
        due.push_back(std::move(m_queue.begin()->second));
        m_queue.erase(m_queue.begin());
    }
    return due;
}

} // namespace yalta::control
