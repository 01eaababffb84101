#include "exec/signal.h"

namespace yalta::exec {

namespace {

constexpr const char *kNames[] = {"Qact", "Qalarm",   "Qcond",   "Qevent", "Qalt",
                                  "Qval", "Qconfirm", "Ract",    "Rcond",  "Revent",
                                  "Ralt", "Rval",     "Rconfirm"};

std::string paramsText(const expr::Params &params) {
    std::string text = "{";
    for (std::size_t i = 0; i < params.size(); ++i) {
        if (i > 0)
            text += ", ";
        text += params[i].name + ": " + expr::valueText(params[i].value);
    }
    return text + "}";
}

} // namespace

Signal Signal::qact(std::string action, std::string word, std::optional<expr::Params> params) {
    Signal s;
    s.kind = SignalKind::Qact;
    s.subject = std::move(action);
    s.word = std::move(word);
    s.params = std::move(params);
    return s;
}

Signal Signal::ract(std::string action, std::string word, std::optional<std::string> reason) {
    Signal s;
    s.kind = SignalKind::Ract;
    s.subject = std::move(action);
    s.word = std::move(word);
    s.reason = std::move(reason);
    return s;
}

const char *signalName(SignalKind kind) {
    return kNames[static_cast<int>(kind)];
}

std::optional<SignalKind> signalKindFromName(const std::string &name) {
    for (int k = 0; k <= static_cast<int>(SignalKind::Rconfirm); ++k)
        if (name == kNames[k])
            return static_cast<SignalKind>(k);
    return std::nullopt;
}

bool isOutput(SignalKind kind) {
    return static_cast<int>(kind) <= static_cast<int>(SignalKind::Qconfirm);
}

void argumentTexts(const Signal &signal, std::vector<std::string> &into) {
    std::size_t count = 0;
    auto next = [&into, &count]() -> std::string & {
        if (count == into.size())
            into.emplace_back();
        return into[count++];
    };
    next().assign(signal.subject);
    switch (signal.kind) {
    case SignalKind::Qact:
    case SignalKind::Qalarm:
    case SignalKind::Ract:
    case SignalKind::Rcond:
        next().assign(signal.word);
        break;
    case SignalKind::Ralt:
        next() = std::to_string(signal.branch);
        break;
    case SignalKind::Rval:
        next() = expr::valueText(signal.value);
        break;
    case SignalKind::Qcond:
    case SignalKind::Qevent:
    case SignalKind::Qalt:
    case SignalKind::Qval:
    case SignalKind::Qconfirm:
    case SignalKind::Revent:
    case SignalKind::Rconfirm:
        break;
    }
    if (signal.params)
        next() = paramsText(*signal.params);
    if (signal.reason)
        next().assign(*signal.reason);
    into.resize(count);
}

std::vector<std::string> argumentTexts(const Signal &signal) {
    std::vector<std::string> args;
    argumentTexts(signal, args);
    return args;
}

std::string toText(const Signal &signal) {
    std::string text = std::string(signalName(signal.kind)) + "(";
    std::vector<std::string> args = argumentTexts(signal);
    for (std::size_t i = 0; i < args.size(); ++i)
        text += (i > 0 ? ", " : "") + args[i];
    return text + ")";
}

} // namespace yalta::exec
