#include "robot/bridge_file.h"

#include "util/files.h"

#include <set>

namespace yalta::robot {

using nlohmann::json;

namespace {

// The primitives the plan language knows (control.md §3): a bridge naming another one
// has a typo, and would otherwise fail only when the plan reaches it.
const std::set<std::string> kPrimitives = {"move",   "track", "grasp", "release",
                                           "insert", "align", "turn",  "wait"};

std::string escaped(const std::string &key) {
    // RFC 6901: ~ and / inside a key.
    std::string out;
    for (char c : key)
        out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return out;
}

struct Checker {
    std::string error;

    bool fail(const std::string &pointer, const std::string &reason) {
        if (error.empty())
            error = (pointer.empty() ? "/" : pointer) + ": " + reason;
        return false;
    }
    bool
    onlyKeys(const json &object, const std::string &pointer, const std::set<std::string> &keys) {
        for (const auto &[key, value] : object.items())
            if (!keys.count(key))
                return fail(pointer + "/" + escaped(key), "unknown key");
        return true;
    }
    bool string(const json &object,
                const std::string &pointer,
                const std::string &key,
                std::string &into,
                bool required) {
        auto it = object.find(key);
        if (it == object.end())
            return !required || fail(pointer, "needs \"" + key + "\"");
        if (!it->is_string() || it->get<std::string>().empty())
            return fail(pointer + "/" + key, "must be a non-empty string");
        into = it->get<std::string>();
        return true;
    }
    bool
    seconds(const json &object, const std::string &pointer, const std::string &key, double &into) {
        auto it = object.find(key);
        if (it == object.end())
            return true;
        if (!it->is_number() || it->get<double>() < 0)
            return fail(pointer + "/" + key, "must be a number of seconds, 0 or more");
        into = it->get<double>();
        return true;
    }
    // A goal template: objects and arrays recurse; {"param": ARG [, "as": ...]} and
    // {"kb": PATH [, "as": ...]} are substitutions.
    bool templ(const json &node, const std::string &pointer) {
        if (node.is_array()) {
            for (std::size_t i = 0; i < node.size(); ++i)
                if (!templ(node[i], pointer + "/" + std::to_string(i)))
                    return false;
            return true;
        }
        if (!node.is_object())
            return true;
        if (node.contains("param") || node.contains("kb")) {
            if (node.contains("param") && node.contains("kb"))
                return fail(pointer, "a substitution takes \"param\" or \"kb\", not both");
            const char *key = node.contains("param") ? "param" : "kb";
            std::string unused;
            if (!onlyKeys(node, pointer, {key, "as"}) || !string(node, pointer, key, unused, true))
                return false;
            if (node.contains("as")) {
                const json &as = node["as"];
                if (!as.is_string() || (as != "point" && as != "array"))
                    return fail(pointer + "/as", "must be \"point\" or \"array\"");
            }
            return true;
        }
        for (const auto &[key, value] : node.items())
            if (!templ(value, pointer + "/" + escaped(key)))
                return false;
        return true;
    }
};

} // namespace

Result<BridgeFile> parseBridge(const std::string &text) {
    json root = json::parse(text, nullptr, false);
    if (root.is_discarded())
        return Result<BridgeFile>::failure("/: not JSON");
    Checker c;
    BridgeFile bridge;
    auto failed = [&] {
        return Result<BridgeFile>::failure(c.error);
    };
    if (!root.is_object())
        return c.fail("", "must be an object"), failed();
    if (!c.onlyKeys(root, "",
                    {"bridge", "accept_timeout", "connect_timeout", "reconnect", "primitives",
                     "topics", "alarm_topic"}))
        return failed();
    if (!root.contains("bridge") || root["bridge"] != 1)
        return c.fail(root.contains("bridge") ? "/bridge" : "", "needs \"bridge\": 1"), failed();
    if (!c.seconds(root, "", "accept_timeout", bridge.acceptTimeout)
        || !c.seconds(root, "", "connect_timeout", bridge.connectTimeout))
        return failed();
    if (!c.string(root, "", "alarm_topic", bridge.alarmTopic, false))
        return failed();
    if (!bridge.alarmTopic.empty() && bridge.alarmTopic.front() != '/')
        return c.fail("/alarm_topic", "must start with /"), failed();
    if (root.contains("reconnect")) {
        const json &r = root["reconnect"];
        if (!r.is_object())
            return c.fail("/reconnect", "must be an object"), failed();
        if (!c.onlyKeys(r, "/reconnect", {"initial", "max"})
            || !c.seconds(r, "/reconnect", "initial", bridge.reconnectInitial)
            || !c.seconds(r, "/reconnect", "max", bridge.reconnectMax))
            return failed();
        if (bridge.reconnectInitial <= 0)
            return c.fail("/reconnect/initial", "must be more than 0"), failed();
    }
    if (root.contains("primitives")) {
        const json &ps = root["primitives"];
        if (!ps.is_object())
            return c.fail("/primitives", "must be an object"), failed();
        for (const auto &[name, p] : ps.items()) {
            const std::string at = "/primitives/" + escaped(name);
            if (!kPrimitives.count(name))
                return c.fail(at, "no such primitive (move, track, grasp, release, insert, "
                                  "align, turn, wait)"),
                       failed();
            if (!p.is_object())
                return c.fail(at, "must be an object"), failed();
            PrimitiveMapping m;
            bool action = p.contains("action");
            if (action == p.contains("service"))
                return c.fail(at, "needs \"action\" or \"service\" (one of them)"), failed();
            m.kind = action ? PrimitiveMapping::Kind::Action : PrimitiveMapping::Kind::Service;
            const char *goalKey = action ? "goal" : "request";
            if (!c.onlyKeys(p, at,
                            {action ? "action" : "service", "type", goalKey, "accept_timeout"})
                || !c.string(p, at, action ? "action" : "service", m.name, true)
                || !c.string(p, at, "type", m.type, true))
                return failed();
            if (p.contains(goalKey)) {
                if (!p[goalKey].is_object())
                    return c.fail(at + "/" + goalKey, "must be an object"), failed();
                if (!c.templ(p[goalKey], at + "/" + goalKey))
                    return failed();
                m.goal = p[goalKey];
            }
            double timeout = bridge.acceptTimeout;
            if (!c.seconds(p, at, "accept_timeout", timeout))
                return failed();
            m.acceptTimeout = timeout;
            bridge.primitives[name] = std::move(m);
        }
    }
    // A mapping without its own accept_timeout takes the file's, whatever the key order.
    if (root.contains("accept_timeout"))
        for (auto &[name, m] : bridge.primitives)
            if (!root["primitives"][name].contains("accept_timeout"))
                m.acceptTimeout = bridge.acceptTimeout;
    for (auto &[name, m] : bridge.primitives)
        if (m.acceptTimeout && *m.acceptTimeout == 0)
            m.acceptTimeout.reset(); // 0: off
    if (root.contains("topics")) {
        const json &ts = root["topics"];
        if (!ts.is_array())
            return c.fail("/topics", "must be an array"), failed();
        for (std::size_t i = 0; i < ts.size(); ++i) {
            const std::string at = "/topics/" + std::to_string(i);
            const json &t = ts[i];
            if (!t.is_object())
                return c.fail(at, "must be an object"), failed();
            TopicMapping m;
            if (!c.onlyKeys(t, at, {"topic", "type", "field", "kb"})
                || !c.string(t, at, "topic", m.topic, true)
                || !c.string(t, at, "type", m.type, false) || !c.string(t, at, "kb", m.kb, true))
                return failed();
            if (t.contains("field") && !t["field"].is_string())
                return c.fail(at + "/field", "must be a string"), failed();
            m.field = t.value("field", "");
            if (m.topic.front() != '/')
                return c.fail(at + "/topic", "must start with /"), failed();
            std::size_t dot = m.kb.find('.');
            if (dot == std::string::npos || dot == 0 || dot + 1 == m.kb.size())
                return c.fail(at + "/kb", "must be OBJECT.ATTRIBUTE"), failed();
            bridge.topics.push_back(std::move(m));
        }
    }
    return Result<BridgeFile>::success(std::move(bridge));
}

Result<BridgeFile> readBridgeFile(const std::string &path) {
    Result<std::string> text = readFile(path);
    if (!text)
        return Result<BridgeFile>::failure(text.error());
    Result<BridgeFile> bridge = parseBridge(text.value());
    if (!bridge)
        return Result<BridgeFile>::failure(path + ": error: " + bridge.error());
    return bridge;
}

} // namespace yalta::robot
