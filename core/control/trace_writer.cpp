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
    m_out.write(m_line.data(), static_cast<std::streamsize>(m_line.size()));
    m_line.clear();
}

void TraceWriter::reaction(long long step,
                           double time,
                           const std::vector<exec::Signal> &inputs,
                           const exec::Reaction &reaction) {
    m_line += "{\"kind\":\"reaction\",\"step\":";
    m_line += std::to_string(step);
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

} // namespace yalta::control
