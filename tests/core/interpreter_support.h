#pragma once

#include "exec/interpreter.h"
#include "lang/analysis.h"
#include "script/environment_script.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace yalta::test {

// A checked plan and an interpreter over it, driven by inputs written as in a script
// ("Ract(a, ok), Rcond(c, nok)") and observed as signal texts ("Qact(a, pre, {})").
class PlanRun {
public:
    explicit PlanRun(const std::string &text)
        : m_analysis(lang::analyze(text)) {
        for (const lang::Diagnostic &d : m_analysis.diagnostics)
            if (d.severity == lang::Severity::Error)
                ADD_FAILURE() << lang::formatDiagnostic("plan", d);
        m_interpreter = std::make_unique<exec::Interpreter>(m_analysis.program);
    }

    std::vector<std::string> react(const std::string &inputs = "") {
        m_last = m_interpreter->react(parseInputs(inputs));
        return texts(m_last.outputs);
    }
    std::vector<std::string> internal() const { return texts(m_last.internal); }
    std::vector<std::string> ignoredReasons() const {
        std::vector<std::string> reasons;
        for (const exec::IgnoredInput &i : m_last.ignored)
            reasons.push_back(i.reason);
        return reasons;
    }
    exec::Interpreter &interpreter() { return *m_interpreter; }

    static std::vector<exec::Signal> parseInputs(const std::string &inputs) {
        std::vector<exec::Signal> signals;
        if (inputs.empty())
            return signals;
        Result<script::EnvironmentScript> script =
            script::parseEnvironmentScript("at 0 send " + inputs);
        EXPECT_TRUE(script) << (script ? "" : script.error());
        if (!script)
            return signals;
        for (const script::ScriptSignal &s : script.value().rules.front().send)
            signals.push_back(script::instantiate(s, exec::Signal{}).value());
        return signals;
    }

    static std::vector<std::string> texts(const std::vector<exec::Signal> &signals) {
        std::vector<std::string> out;
        for (const exec::Signal &s : signals)
            out.push_back(exec::toText(s));
        return out;
    }

private:
    lang::Analysis m_analysis;
    std::unique_ptr<exec::Interpreter> m_interpreter;
    exec::Reaction m_last;
};

using Texts = std::vector<std::string>;

} // namespace yalta::test
