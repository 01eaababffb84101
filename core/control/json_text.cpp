#include "control/json_text.h"

#include <cmath>
#include <cstdio>

namespace yalta::control {

void appendJsonString(std::string &out, const std::string &text) {
    out += '"';
    for (char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\r':
            out += "\\r";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char escaped[8];
                std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
                out += escaped;
            } else {
                out += c; // UTF-8 passes through as it is
            }
        }
    }
    out += '"';
}

void appendJsonNumber(std::string &out, double number) {
    if (!std::isfinite(number)) {
        out += "null"; // JSON has no infinity
        return;
    }
    out += expr::numberText(number);
}

void appendJsonValue(std::string &out, const expr::Value &value) {
    struct Visitor {
        std::string &out;
        void operator()(std::monostate) const { out += "null"; }
        void operator()(bool b) const { out += b ? "true" : "false"; }
        void operator()(double d) const { appendJsonNumber(out, d); }
        void operator()(const std::string &s) const { appendJsonString(out, s); }
        void operator()(const expr::Vec3 &v) const {
            out += '[';
            appendJsonNumber(out, v.x);
            out += ',';
            appendJsonNumber(out, v.y);
            out += ',';
            appendJsonNumber(out, v.z);
            out += ']';
        }
    };
    std::visit(Visitor{out}, value);
}

void appendJsonSignal(std::string &out, const exec::Signal &s) {
    out += "[\"";
    out += exec::signalName(s.kind);
    out += "\",";
    appendJsonString(out, s.subject);
    switch (s.kind) {
    case exec::SignalKind::Qact:
    case exec::SignalKind::Qalarm:
    case exec::SignalKind::Ract:
    case exec::SignalKind::Rcond:
        out += ',';
        appendJsonString(out, s.word);
        break;
    case exec::SignalKind::Ralt:
        out += ',';
        out += std::to_string(s.branch);
        break;
    case exec::SignalKind::Rval:
        out += ',';
        appendJsonValue(out, s.value);
        break;
    default:
        break;
    }
    if (s.params) {
        out += ",{";
        for (std::size_t i = 0; i < s.params->size(); ++i) {
            if (i > 0)
                out += ',';
            appendJsonString(out, (*s.params)[i].name);
            out += ':';
            appendJsonValue(out, (*s.params)[i].value);
        }
        out += '}';
    }
    if (s.reason) {
        out += ',';
        appendJsonString(out, *s.reason);
    }
    out += ']';
}

} // namespace yalta::control
