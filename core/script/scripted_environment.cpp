#include "script/scripted_environment.h"

#include "exec/sexpr_codec.h"

namespace yalta::script {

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
        Result<bool> answered = respondTo(output, now);
        if (!answered)
            return Status::failure(answered.error());
    }
    return succeeded();
}

Result<bool> ScriptedEnvironment::respondTo(const exec::Signal &output, double now) {
    // The output's argument texts, made once for every rule that looks at them.
    std::vector<std::string> &args = m_arguments;
    bool made = false;
    for (std::size_t r = 0; r < m_script.rules.size(); ++r) {
        const ScriptRule &rule = m_script.rules[r];
        if (rule.isAt || (rule.times && m_uses[r] >= *rule.times)
            || rule.pattern.kind != output.kind)
            continue;
        if (!made) {
            exec::argumentTexts(output, args);
            made = true;
        }
        if (!matches(rule.pattern, args))
            continue;
        ++m_uses[r];
        for (const ScriptSignal &signal : rule.send) {
            Result<exec::Signal> input = instantiate(signal, output, args);
            if (!input)
                return Result<bool>::failure(input.error());
            schedule(now + rule.delay, std::move(input).value());
        }
        return Result<bool>::success(true);
    }
    return Result<bool>::success(false);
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

lang::SExpr ScriptedEnvironment::progress() const {
    using namespace exec;
    std::vector<lang::SExpr> uses;
    for (int n : m_uses)
        uses.push_back(numberExpr(n));
    std::vector<lang::SExpr> items{formExpr("hash", {stringExpr(m_script.hash)}),
                                   formExpr("uses", std::move(uses)),
                                   formExpr("order", {numberExpr(static_cast<double>(m_order))})};
    for (const auto &[when, signal] : m_queue)
        items.push_back(formExpr("input", {numberExpr(when.first), signalExpr(signal)}));
    return formExpr("script", std::move(items));
}

bool ScriptedEnvironment::sameScript(const lang::SExpr &progress) const {
    for (const lang::SExpr &item : progress.items)
        if (exec::isForm(item, "hash") && item.items.size() == 2)
            return item.items[1].kind == lang::SExpr::Kind::String
                   && item.items[1].text == m_script.hash;
    return false;
}

Status ScriptedEnvironment::restore(const lang::SExpr &progress) {
    using namespace exec;
    std::vector<int> uses(m_script.rules.size(), 0);
    std::multimap<std::pair<double, long long>, Signal> queue;
    long long order = 0;
    long long next = 0; // the order of each input, as it was scheduled
    for (std::size_t i = 1; i < progress.items.size(); ++i) {
        const lang::SExpr &item = progress.items[i];
        if (isForm(item, "hash"))
            continue;
        if (isForm(item, "uses")) {
            if (item.items.size() != uses.size() + 1)
                return Status::failure(placeOf(item) + "expected a use count for each of the "
                                       + std::to_string(uses.size()) + " rules of the script");
            for (std::size_t r = 0; r < uses.size(); ++r) {
                Result<long long> n = integerOf(item.items[r + 1], "a use count");
                if (!n || n.value() < 0 || n.value() > 2'000'000'000)
                    return Status::failure(placeOf(item.items[r + 1]) + "expected a use count");
                uses[r] = static_cast<int>(n.value());
            }
        } else if (isForm(item, "order") && item.items.size() == 2) {
            Result<long long> n = integerOf(item.items[1], "an order");
            if (!n)
                return Status::failure(n.error());
            order = n.value();
        } else if (isForm(item, "input") && item.items.size() == 3) {
            Result<double> when = numberOf(item.items[1], "a time");
            if (!when)
                return Status::failure(when.error());
            Result<Signal> signal = signalFromExpr(item.items[2]);
            if (!signal)
                return Status::failure(signal.error());
            if (isOutput(signal.value().kind))
                return Status::failure(placeOf(item.items[2]) + "an output is no scheduled input");
            queue.emplace(std::make_pair(when.value(), next++), signal.value());
        } else {
            return Status::failure(placeOf(item)
                                   + "expected (hash H), (uses N ...), (order N) "
                                     "or (input TIME SIGNAL)");
        }
    }
    m_uses = std::move(uses);
    m_queue = std::move(queue);
    m_order = std::max(order, next);
    return succeeded();
}

} // namespace yalta::script
