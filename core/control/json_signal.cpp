#include "control/json_signal.h"

namespace yalta::control {

namespace {

Result<expr::Value> valueFromJson(const nlohmann::ordered_json &json) {
    using Made = Result<expr::Value>;
    if (json.is_null())
        return Made::success(expr::Value{});
    if (json.is_boolean())
        return Made::success(expr::Value{json.get<bool>()});
    if (json.is_number())
        return Made::success(expr::Value{json.get<double>()});
    if (json.is_string())
        return Made::success(expr::Value{json.get<std::string>()});
    if (json.is_array() && json.size() == 3 && json[0].is_number() && json[1].is_number()
        && json[2].is_number())
        return Made::success(expr::Value{
            expr::Vec3{json[0].get<double>(), json[1].get<double>(), json[2].get<double>()}});
    return Made::failure("a value must be null, a truth value, a number, a string or [x, y, z], "
                         "not "
                         + json.dump());
}

// The kinds whose third element is a word (appendJsonSignal's switch).
bool hasWord(exec::SignalKind kind) {
    using exec::SignalKind;
    return kind == SignalKind::Qact || kind == SignalKind::Qalarm || kind == SignalKind::Ract
           || kind == SignalKind::Rcond;
}

} // namespace

Result<exec::Signal> signalFromJson(const nlohmann::ordered_json &json) {
    using Made = Result<exec::Signal>;
    if (!json.is_array() || json.size() < 2 || !json[0].is_string() || !json[1].is_string())
        return Made::failure("a signal must be [\"Name\", subject, ...], not " + json.dump());
    const std::optional<exec::SignalKind> kind =
        exec::signalKindFromName(json[0].get<std::string>());
    if (!kind)
        return Made::failure("unknown signal " + json[0].dump());
    exec::Signal s;
    s.kind = *kind;
    s.subject = json[1].get<std::string>();
    std::size_t next = 2;
    if (hasWord(s.kind)) {
        if (json.size() <= next || !json[next].is_string())
            return Made::failure(json[0].get<std::string>() + " needs a word: " + json.dump());
        s.word = json[next++].get<std::string>();
    } else if (s.kind == exec::SignalKind::Ralt) {
        if (json.size() <= next || !json[next].is_number_integer())
            return Made::failure("Ralt needs a branch number: " + json.dump());
        s.branch = json[next++].get<long long>();
    } else if (s.kind == exec::SignalKind::Rval) {
        if (json.size() <= next)
            return Made::failure("Rval needs a value: " + json.dump());
        Result<expr::Value> value = valueFromJson(json[next++]);
        if (!value)
            return Made::failure(value.error());
        s.value = value.value();
    }
    if (next < json.size() && json[next].is_object()) {
        expr::Params params;
        const nlohmann::ordered_json &object = json[next];
        for (auto it = object.begin(); it != object.end(); ++it) {
            Result<expr::Value> value = valueFromJson(it.value());
            if (!value)
                return Made::failure("parameter " + it.key() + ": " + value.error());
            params.push_back(expr::Param{it.key(), value.value()});
        }
        s.params = std::move(params);
        ++next;
    }
    if (next < json.size() && json[next].is_string())
        s.reason = json[next++].get<std::string>();
    if (next != json.size())
        return Made::failure("unexpected " + json[next].dump() + " in " + json.dump());
    return Made::success(std::move(s));
}

} // namespace yalta::control
