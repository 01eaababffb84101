#include "kb/world_file.h"

#include <algorithm>
#include <set>

namespace yalta::kb {

namespace {

using nlohmann::json;

// A JSON pointer token (RFC 6901): '~' and '/' are escaped.
std::string token(const std::string &key) {
    std::string out;
    for (char c : key)
        out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return out;
}

std::string child(const std::string &path, const std::string &key) {
    return path + "/" + token(key);
}

std::string child(const std::string &path, std::size_t index) {
    return path + "/" + std::to_string(index);
}

Status refuse(const std::string &path, const std::string &reason) {
    return Status::failure((path.empty() ? std::string("/") : path) + ": " + reason);
}

const char *jsonType(const json &j) {
    switch (j.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::boolean:
        return "a truth value";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
        return "a number";
    case json::value_t::string:
        return "a string";
    case json::value_t::array:
        return "an array";
    case json::value_t::object:
        return "an object";
    default:
        return "an unsupported value";
    }
}

Status expect(const json &j, bool ok, const std::string &path, const char *what) {
    if (ok)
        return succeeded();
    return refuse(path, std::string("expected ") + what + ", found " + jsonType(j));
}

bool validName(const std::string &name) {
    return !name.empty() && name.find('.') == std::string::npos;
}

Status checkKeys(const json &object,
                 const std::string &path,
                 std::initializer_list<const char *> allowed) {
    for (const auto &item : object.items()) {
        const std::string &key = item.key();
        bool known =
            std::any_of(allowed.begin(), allowed.end(), [&](const char *k) { return key == k; });
        if (!known) {
            std::string list;
            for (const char *k : allowed)
                list += std::string(list.empty() ? "" : ", ") + k;
            return refuse(child(path, key), "unknown key (expected one of " + list + ")");
        }
    }
    return succeeded();
}

// A value of the store: a number, a truth value, a string or a vector of three numbers.
Result<expr::Value> readValue(const json &j, const std::string &path) {
    using R = Result<expr::Value>;
    if (j.is_null())
        return R::success(expr::Value{});
    if (j.is_boolean())
        return R::success(j.get<bool>());
    if (j.is_number())
        return R::success(j.get<double>());
    if (j.is_string())
        return R::success(j.get<std::string>());
    if (j.is_array()) {
        if (j.size() != 3)
            return R::failure(path + ": expected a vector of 3 numbers, found an array of "
                              + std::to_string(j.size()));
        double xyz[3];
        for (std::size_t i = 0; i < 3; ++i) {
            Status n = expect(j[i], j[i].is_number(), child(path, i), "a number");
            if (!n)
                return R::failure(n.error());
            xyz[i] = j[i].get<double>();
        }
        return R::success(expr::Vec3{xyz[0], xyz[1], xyz[2]});
    }
    return R::failure(path
                      + ": expected a number, a truth value, a string, null or a vector "
                        "of 3 numbers, found "
                      + jsonType(j));
}

// The attributes the world reads must have its types wherever they are given.
Status checkKnownAttribute(const std::string &name, const expr::Value &v, const std::string &path) {
    if (name == "position" || name == "base")
        if (!std::holds_alternative<expr::Vec3>(v))
            return refuse(path, "expected a vector of 3 numbers");
    if (name == "speed" || name == "reach") {
        const double *d = std::get_if<double>(&v);
        if (!d || *d < 0)
            return refuse(path, "expected a number >= 0");
    }
    if (name == "effector" && !std::holds_alternative<bool>(v))
        return refuse(path, "expected a truth value");
    return succeeded();
}

Result<expr::Value> readAttribute(const std::string &name, const json &j, const std::string &path) {
    Result<expr::Value> v = readValue(j, path);
    if (!v)
        return v;
    Status known = checkKnownAttribute(name, v.value(), path);
    if (!known)
        return Result<expr::Value>::failure(known.error());
    return v;
}

// Builds the knowledge base of a world document, section by section; the first offence
// ends it, and the caller drops what was built (never half-loaded).
class WorldReader {
public:
    explicit WorldReader(const json &document)
        : m_doc(document) {}

    Result<WorldFile> read() {
        Status s = readAll();
        if (!s)
            return Result<WorldFile>::failure(s.error());
        m_file.kb.clearHistory();
        return Result<WorldFile>::success(std::move(m_file));
    }

private:
    Status readAll() {
        Status s = expect(m_doc, m_doc.is_object(), "", "an object");
        if (s)
            s = checkKeys(m_doc, "",
                          {"classes", "objects", "facts", "variables", "faults", "state"});
        if (s && !m_doc.contains("objects"))
            s = refuse("", "missing key \"objects\"");
        if (s && m_doc.contains("classes"))
            s = readClasses(m_doc["classes"], "/classes");
        if (s)
            s = readObjects(m_doc["objects"], "/objects");
        if (s && m_doc.contains("facts"))
            s = readFacts(m_doc["facts"], "/facts");
        if (s && m_doc.contains("variables"))
            s = readVariables(m_doc["variables"], "/variables");
        if (s && m_doc.contains("faults"))
            s = readFaults(m_doc["faults"], "/faults");
        // The simulated world's own state, saved by a checkpoint: the world reads it.
        if (s && m_doc.contains("state")) {
            s = expect(m_doc["state"], m_doc["state"].is_object(), "/state", "an object");
            if (s)
                m_file.worldState = m_doc["state"];
        }
        return s;
    }

    Status readClasses(const json &classes, const std::string &path) {
        Status s = expect(classes, classes.is_object(), path, "an object");
        for (auto it = classes.begin(); s && it != classes.end(); ++it) {
            std::string at = child(path, it.key());
            s = expect(*it, it->is_object(), at, "an object");
            if (s)
                s = checkKeys(*it, at, {"parent", "attributes"});
            if (s && !validName(it.key()))
                s = refuse(at, "a class name is not empty and has no '.'");
            if (s && it->contains("parent")) {
                const json &p = (*it)["parent"];
                s = expect(p, p.is_string(), child(at, "parent"), "a string");
                if (s && !classes.contains(p.get<std::string>()))
                    s = refuse(child(at, "parent"), "unknown class '" + p.get<std::string>() + "'");
            }
            if (s && it->contains("attributes"))
                s = expect((*it)["attributes"], (*it)["attributes"].is_object(),
                           child(at, "attributes"), "an object");
        }
        // Parents are defined before their children, whatever the order of the keys.
        for (auto it = classes.begin(); s && it != classes.end(); ++it)
            s = defineClass(classes, it.key(), {});
        return s;
    }

    Status
    defineClass(const json &classes, const std::string &name, std::vector<std::string> chain) {
        if (m_file.kb.findClass(name))
            return succeeded();
        std::string at = child("/classes", name);
        if (std::find(chain.begin(), chain.end(), name) != chain.end()) {
            std::string cycle;
            for (const std::string &c : chain)
                cycle += c + " -> ";
            return refuse(child(at, "parent"), "cycle in class inheritance: " + cycle + name);
        }
        chain.push_back(name);
        const json &def = classes[name];
        std::string parent = def.contains("parent") ? def["parent"].get<std::string>() : "";
        if (!parent.empty()) {
            Status s = defineClass(classes, parent, chain);
            if (!s)
                return s;
        }
        Attributes defaults;
        if (def.contains("attributes"))
            for (const auto &[key, value] : def["attributes"].items()) {
                Result<expr::Value> v =
                    readAttribute(key, value, child(child(at, "attributes"), key));
                if (!v)
                    return Status::failure(v.error());
                defaults[key] = v.value();
            }
        return m_file.kb.defineClass(name, parent, std::move(defaults));
    }

    Status readObjects(const json &objects, const std::string &path) {
        Status s = expect(objects, objects.is_object(), path, "an object");
        for (auto it = objects.begin(); s && it != objects.end(); ++it)
            s = readObject(it.key(), *it, child(path, it.key()));
        for (auto it = objects.begin(); s && it != objects.end(); ++it)
            if (it->contains("contains"))
                s = readContains(it.key(), (*it)["contains"],
                                 child(child(path, it.key()), "contains"));
        return s;
    }

    Status readObject(const std::string &name, const json &object, const std::string &path) {
        Status s = expect(object, object.is_object(), path, "an object");
        if (s && !validName(name))
            return refuse(path, "an object name is not empty and has no '.'");
        if (s && !object.contains("class"))
            return refuse(path, "missing key \"class\"");
        if (!s)
            return s;
        const json &c = object["class"];
        s = expect(c, c.is_string(), child(path, "class"), "a string");
        if (s && !m_file.kb.findClass(c.get<std::string>()))
            return refuse(child(path, "class"), "unknown class '" + c.get<std::string>() + "'");
        if (s && object.contains("contains"))
            s = expect(object["contains"], object["contains"].is_array(), child(path, "contains"),
                       "an array of object names");
        Attributes values;
        for (auto it = object.begin(); s && it != object.end(); ++it) {
            if (it.key() == "class" || it.key() == "contains")
                continue;
            if (!validName(it.key()))
                return refuse(child(path, it.key()),
                              "an attribute name is not empty and has no '.'");
            Result<expr::Value> v = readAttribute(it.key(), *it, child(path, it.key()));
            if (!v)
                return Status::failure(v.error());
            values[it.key()] = v.value();
        }
        if (s)
            s = m_file.kb.createObject(name, c.get<std::string>(), std::move(values));
        return s;
    }

    Status readContains(const std::string &container, const json &list, const std::string &path) {
        for (std::size_t i = 0; i < list.size(); ++i) {
            std::string at = child(path, i);
            Status s = expect(list[i], list[i].is_string(), at, "an object name");
            if (!s)
                return s;
            std::string name = list[i].get<std::string>();
            const ObjectDef *inner = m_file.kb.findObject(name);
            if (!inner)
                return refuse(at, "unknown object '" + name + "'");
            if (name == container || m_file.kb.isInside(container, name))
                return refuse(at, "cycle in contains: '" + name + "' contains '" + container + "'");
            if (!inner->container.empty())
                return refuse(at,
                              "'" + name + "' is already contained in '" + inner->container + "'");
            s = m_file.kb.setContainer(name, container);
            if (!s)
                return refuse(at, s.error());
        }
        return succeeded();
    }

    Status readFacts(const json &facts, const std::string &path) {
        Status s = expect(facts, facts.is_array(), path, "an array of facts");
        for (std::size_t i = 0; s && i < facts.size(); ++i) {
            const json &tuple = facts[i];
            std::string at = child(path, i);
            s = expect(tuple, tuple.is_array() && !tuple.empty(), at,
                       "a fact [relation, argument ...]");
            if (s)
                s = expect(tuple[0], tuple[0].is_string() && validName(tuple[0].get<std::string>()),
                           child(at, 0), "a relation name");
            Fact fact;
            for (std::size_t a = 1; s && a < tuple.size(); ++a) {
                Result<expr::Value> v = readValue(tuple[a], child(at, a));
                if (!v)
                    return Status::failure(v.error());
                fact.args.push_back(v.value());
            }
            if (!s)
                return s;
            fact.relation = tuple[0].get<std::string>();
            if (m_file.kb.hasFact(fact))
                return refuse(at, "duplicate fact " + factText(fact));
            s = m_file.kb.addFact(fact);
        }
        return s;
    }

    Status readVariables(const json &variables, const std::string &path) {
        Status s = expect(variables, variables.is_object(), path, "an object");
        for (auto it = variables.begin(); s && it != variables.end(); ++it) {
            std::string at = child(path, it.key());
            if (!validName(it.key()))
                return refuse(at, "a variable name is not empty and has no '.'");
            Result<expr::Value> v = readValue(*it, at);
            if (!v)
                return Status::failure(v.error());
            s = m_file.kb.setValue(it.key(), v.value());
        }
        return s;
    }

    Status readFaults(const json &faults, const std::string &path) {
        Status s = expect(faults, faults.is_array(), path, "an array of faults");
        for (std::size_t i = 0; s && i < faults.size(); ++i)
            s = readFault(faults[i], child(path, i));
        return s;
    }

    Status readFault(const json &f, const std::string &path) {
        Status s = expect(f, f.is_object(), path, "an object");
        if (s)
            s = checkKeys(f, path, {"at", "effector", "kind", "for"});
        for (const char *key : {"at", "effector", "kind"})
            if (s && !f.contains(key))
                s = refuse(path, std::string("missing key \"") + key + "\"");
        if (!s)
            return s;
        FaultSpec fault;
        s = expect(f["at"], f["at"].is_number() && f["at"].get<double>() >= 0, child(path, "at"),
                   "a time >= 0");
        if (s)
            s = expect(f["effector"], f["effector"].is_string(), child(path, "effector"),
                       "a string");
        if (!s)
            return s;
        fault.at = f["at"].get<double>();
        fault.effector = f["effector"].get<std::string>();
        if (m_file.kb.read(fault.effector + ".effector") != std::optional<expr::Value>(true))
            return refuse(child(path, "effector"), "'" + fault.effector + "' is not an effector");
        std::string kind = f["kind"].is_string() ? f["kind"].get<std::string>() : "";
        if (kind != "blocked" && kind != "slip")
            return refuse(child(path, "kind"), "expected \"blocked\" or \"slip\"");
        fault.kind = kind == "blocked" ? FaultKind::Blocked : FaultKind::Slip;
        if (fault.kind == FaultKind::Slip && f.contains("for"))
            return refuse(child(path, "for"), "a slip is instantaneous: it has no \"for\"");
        if (fault.kind == FaultKind::Blocked) {
            if (!f.contains("for"))
                return refuse(path, "missing key \"for\" (how long the effector is blocked)");
            s = expect(f["for"], f["for"].is_number() && f["for"].get<double>() > 0,
                       child(path, "for"), "a duration > 0");
            if (!s)
                return s;
            fault.duration = f["for"].get<double>();
        }
        m_file.faults.push_back(fault);
        return succeeded();
    }

    const json &m_doc;
    WorldFile m_file;
};

// Finds the first duplicate key while the text is parsed: the parser's events give the
// nesting, and a stack of frames gives each key's JSON path.
class DuplicateKeys {
public:
    bool event(int, json::parse_event_t e, const json &parsed) {
        switch (e) {
        case json::parse_event_t::object_start:
        case json::parse_event_t::array_start:
            m_frames.push_back(Frame{e == json::parse_event_t::array_start, 0, {}, {}});
            break;
        case json::parse_event_t::key: {
            Frame &top = m_frames.back();
            top.key = parsed.get<std::string>();
            if (!top.keys.insert(top.key).second && m_error.empty())
                m_error = path() + ": duplicate key";
            break;
        }
        case json::parse_event_t::object_end:
        case json::parse_event_t::array_end:
            m_frames.pop_back();
            next();
            break;
        case json::parse_event_t::value:
            next();
            break;
        }
        return true;
    }
    const std::string &error() const { return m_error; }

private:
    struct Frame {
        bool array = false;
        std::size_t index = 0;
        std::string key;
        std::set<std::string> keys;
    };

    // A value ended: the enclosing array moves to its next element.
    void next() {
        if (!m_frames.empty() && m_frames.back().array)
            ++m_frames.back().index;
    }
    std::string path() const {
        std::string p;
        for (const Frame &f : m_frames)
            p = f.array ? child(p, f.index) : child(p, f.key);
        return p;
    }

    std::vector<Frame> m_frames;
    std::string m_error;
};

} // namespace

Result<WorldFile> readWorldJson(const json &document) {
    return WorldReader(document).read();
}

Result<WorldFile> readWorldFile(const std::string &text) {
    DuplicateKeys duplicates;
    json document;
    try {
        document = json::parse(text, [&](int depth, json::parse_event_t e, json &parsed) {
            return duplicates.event(depth, e, parsed);
        });
    } catch (const json::exception &error) {
        // nlohmann reports syntax errors (and numbers too large for a double) by exception;
        // it stops here, inside the library.
        return Result<WorldFile>::failure(std::string("not JSON: ") + error.what());
    }
    if (!duplicates.error().empty())
        return Result<WorldFile>::failure(duplicates.error());
    return readWorldJson(document);
}

} // namespace yalta::kb
