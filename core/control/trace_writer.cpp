#include "control/trace_writer.h"

#include "control/json_text.h"

namespace yalta::control {

namespace {

void appendSignals(std::string &out, const char *key, const std::vector<exec::Signal> &signals) {
    out += ",\"";
    out += key;
    out += "\":[";
    for (std::size_t i = 0; i < signals.size(); ++i) {
        if (i > 0)
            out += ',';
        appendJsonSignal(out, signals[i]);
    }
    out += ']';
}

} // namespace

void TraceWriter::flushLine() {
    m_line += '\n';
    // Straight to the stream's buffer: a line per reaction, and ostream::write's sentry
    // cost as much as the line. A short write marks the stream bad, as write would.
    auto size = static_cast<std::streamsize>(m_line.size());
    std::streambuf *buffer = m_out.rdbuf();
    if (!m_out.good() || !buffer || buffer->sputn(m_line.data(), size) != size)
        m_out.setstate(std::ios::badbit);
    m_line.clear();
}

void TraceWriter::reaction(long long step,
                           double time,
                           const std::vector<exec::Signal> &inputs,
                           const exec::Reaction &reaction) {
    writeReaction(nullptr, step, time, inputs, reaction);
}

void TraceWriter::backupReaction(const std::string &backup,
                                 long long step,
                                 double time,
                                 const std::vector<exec::Signal> &inputs,
                                 const exec::Reaction &reaction) {
    writeReaction(&backup, step, time, inputs, reaction);
}

void TraceWriter::writeReaction(const std::string *backup,
                                long long step,
                                double time,
                                const std::vector<exec::Signal> &inputs,
                                const exec::Reaction &reaction) {
    m_line += "{\"kind\":\"reaction\",\"step\":";
    m_line += std::to_string(step);
    if (backup) {
        m_line += ",\"plan\":";
        appendJsonString(m_line, *backup);
    }
    m_line += ",\"time\":";
    appendJsonNumber(m_line, time);
    appendSignals(m_line, "in", inputs);
    appendSignals(m_line, "out", reaction.outputs);
    appendSignals(m_line, "internal", reaction.internal);
    m_line += ",\"ignored\":[";
    for (std::size_t i = 0; i < reaction.ignored.size(); ++i) {
        if (i > 0)
            m_line += ',';
        m_line += "{\"signal\":";
        appendJsonSignal(m_line, reaction.ignored[i].signal);
        m_line += ",\"reason\":";
        appendJsonString(m_line, reaction.ignored[i].reason);
        m_line += '}';
    }
    m_line += "]}";
    flushLine();
}

void TraceWriter::end(const std::string &outcome,
                      long long step,
                      double time,
                      const std::vector<exec::Waiting> &waiting,
                      std::size_t undelivered) {
    m_line += "{\"kind\":\"end\",\"outcome\":";
    appendJsonString(m_line, outcome);
    m_line += ",\"step\":";
    m_line += std::to_string(step);
    m_line += ",\"time\":";
    appendJsonNumber(m_line, time);
    m_line += ",\"waiting\":[";
    for (std::size_t i = 0; i < waiting.size(); ++i) {
        if (i > 0)
            m_line += ',';
        m_line += "{\"node\":";
        appendJsonString(m_line, waiting[i].node);
        m_line += ",\"what\":";
        appendJsonString(m_line, waiting[i].what);
        m_line += ",\"name\":";
        appendJsonString(m_line, waiting[i].name);
        m_line += ",\"state\":";
        appendJsonString(m_line, waiting[i].state);
        m_line += '}';
    }
    m_line += "],\"undelivered\":";
    m_line += std::to_string(undelivered);
    m_line += '}';
    flushLine();
    m_out.flush();
}

void TraceWriter::startEvent(const char *kind, double time) {
    m_line += "{\"kind\":\"";
    m_line += kind;
    m_line += "\",\"time\":";
    appendJsonNumber(m_line, time);
}

void TraceWriter::field(const char *key, const std::string &text) {
    m_line += ",\"";
    m_line += key;
    m_line += "\":";
    appendJsonString(m_line, text);
}

void TraceWriter::kbChanged(const kb::Change &change) {
    startEvent("kb", change.time);
    field("change", kb::changeKindName(change.kind));
    field("subject", change.subject);
    if (!std::holds_alternative<std::monostate>(change.before)) {
        m_line += ",\"before\":";
        appendJsonValue(m_line, change.before);
    }
    if (!std::holds_alternative<std::monostate>(change.after)) {
        m_line += ",\"after\":";
        appendJsonValue(m_line, change.after);
    }
    m_line += '}';
    flushLine();
}

void TraceWriter::ruleFired(const kb::RuleFiring &firing) {
    startEvent("rule", firing.time);
    field("rule", firing.rule);
    field("action", firing.action);
    m_line += ",\"values\":{";
    for (std::size_t i = 0; i < firing.values.size(); ++i) {
        if (i > 0)
            m_line += ',';
        appendJsonString(m_line, firing.values[i].first);
        m_line += ':';
        appendJsonValue(m_line, firing.values[i].second);
    }
    m_line += "},\"facts\":{";
    for (std::size_t i = 0; i < firing.facts.size(); ++i) {
        if (i > 0)
            m_line += ',';
        appendJsonString(m_line, firing.facts[i].first);
        m_line += firing.facts[i].second ? ":true" : ":false";
    }
    m_line += "}}";
    flushLine();
}

void TraceWriter::robot(double time,
                        const std::string &action,
                        const std::string &what,
                        const std::string &reason) {
    startEvent("robot", time);
    field("action", action);
    field("event", what);
    if (!reason.empty())
        field("detail", reason);
    m_line += '}';
    flushLine();
}

void TraceWriter::alarm(double time,
                        const std::string &action,
                        const std::string &cause,
                        const std::string &reason) {
    startEvent("alarm", time);
    field("action", action);
    field("cause", cause);
    field("reason", reason);
    m_line += '}';
    flushLine();
}

void TraceWriter::operatorInput(double time, const exec::Signal &input) {
    startEvent("operator", time);
    m_line += ",\"signal\":";
    appendJsonSignal(m_line, input);
    m_line += '}';
    flushLine();
}

void TraceWriter::operatorEdit(double time, const std::string &what) {
    startEvent("operator", time);
    field("edit", what);
    m_line += '}';
    flushLine();
}

} // namespace yalta::control
