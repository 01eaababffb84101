#include "kb/knowledge_base.h"

#include <algorithm>

namespace yalta::kb {

namespace {

// Names join into paths with '.', so a name holds none (language.md §1).
bool validName(const std::string &name) {
    return !name.empty() && name.find('.') == std::string::npos;
}

Status failed(std::string message) {
    return Status::failure(std::move(message));
}

} // namespace

Status KnowledgeBase::defineClass(const std::string &name,
                                  const std::string &parent,
                                  Attributes defaults) {
    if (!validName(name))
        return failed("invalid class name '" + name + "'");
    if (m_classes.count(name))
        return failed("class '" + name + "' already exists");
    if (!parent.empty() && !m_classes.count(parent))
        return failed("unknown parent class '" + parent + "'");
    m_classes[name] = ClassDef{name, parent, std::move(defaults)};
    record(ChangeKind::DefineClass, name, {}, parent);
    return succeeded();
}

Status KnowledgeBase::destroyClass(const std::string &name) {
    if (!m_classes.count(name))
        return failed("unknown class '" + name + "'");
    for (const auto &[other, def] : m_classes)
        if (def.parent == name)
            return failed("class '" + name + "' is the parent of '" + other + "'");
    for (const auto &[object, def] : m_objects)
        if (def.className == name)
            return failed("class '" + name + "' has the instance '" + object + "'");
    m_classes.erase(name);
    record(ChangeKind::DestroyClass, name, {}, {});
    return succeeded();
}

const ClassDef *KnowledgeBase::findClass(const std::string &name) const {
    auto it = m_classes.find(name);
    return it == m_classes.end() ? nullptr : &it->second;
}

bool KnowledgeBase::isA(const std::string &object, const std::string &className) const {
    const ObjectDef *o = findObject(object);
    for (const ClassDef *c = o ? findClass(o->className) : nullptr; c; c = findClass(c->parent))
        if (c->name == className)
            return true;
    return false;
}

Status KnowledgeBase::createObject(const std::string &name,
                                   const std::string &className,
                                   Attributes values) {
    if (!validName(name))
        return failed("invalid object name '" + name + "'");
    if (m_objects.count(name))
        return failed("object '" + name + "' already exists");
    if (!m_classes.count(className))
        return failed("unknown class '" + className + "'");
    m_objects[name] = ObjectDef{name, className, std::move(values), {}, {}};
    record(ChangeKind::CreateObject, name, {}, className);
    return succeeded();
}

Status KnowledgeBase::destroyObject(const std::string &name) {
    auto it = m_objects.find(name);
    if (it == m_objects.end())
        return failed("unknown object '" + name + "'");
    if (!it->second.contains.empty())
        return failed("object '" + name + "' still contains '" + it->second.contains.front() + "'");
    if (!it->second.container.empty()) {
        Status out = setContainer(name, "");
        if (!out)
            return out;
    }
    std::string className = it->second.className;
    m_objects.erase(it);
    record(ChangeKind::DestroyObject, name, className, {});
    return succeeded();
}

const ObjectDef *KnowledgeBase::findObject(const std::string &name) const {
    auto it = m_objects.find(name);
    return it == m_objects.end() ? nullptr : &it->second;
}

std::vector<std::string> KnowledgeBase::objectNames() const {
    std::vector<std::string> names;
    names.reserve(m_objects.size());
    for (const auto &entry : m_objects)
        names.push_back(entry.first);
    std::sort(names.begin(), names.end());
    return names;
}

Status KnowledgeBase::setContainer(const std::string &child, const std::string &container) {
    auto it = m_objects.find(child);
    if (it == m_objects.end())
        return failed("unknown object '" + child + "'");
    if (!container.empty()) {
        if (!m_objects.count(container))
            return failed("unknown object '" + container + "'");
        if (container == child || isInside(container, child))
            return failed("'" + child + "' cannot contain '" + container
                          + "', which it is inside of");
    }
    std::string old = it->second.container;
    if (old == container)
        return succeeded();
    if (!old.empty()) {
        std::vector<std::string> &siblings = m_objects[old].contains;
        siblings.erase(std::find(siblings.begin(), siblings.end(), child));
    }
    if (!container.empty())
        m_objects[container].contains.push_back(child);
    it->second.container = container;
    record(ChangeKind::SetContainer, child, old, container);
    return succeeded();
}

bool KnowledgeBase::isInside(const std::string &object, const std::string &ancestor) const {
    for (const ObjectDef *o = findObject(object); o && !o->container.empty();
         o = findObject(o->container))
        if (o->container == ancestor)
            return true;
    return false;
}

Status KnowledgeBase::setValue(const std::string &path, expr::Value value) {
    std::size_t dot = path.find('.');
    if (dot == std::string::npos) {
        if (!validName(path))
            return failed("invalid variable name '" + path + "'");
        auto it = m_variables.find(path);
        expr::Value before = it == m_variables.end() ? expr::Value{} : it->second;
        if (it != m_variables.end() && before == value)
            return succeeded();
        m_variables[path] = value;
        record(ChangeKind::SetValue, path, std::move(before), std::move(value));
        return succeeded();
    }
    std::string objectName = path.substr(0, dot);
    std::string name = path.substr(dot + 1);
    auto it = m_objects.find(objectName);
    if (it == m_objects.end())
        return failed("unknown object '" + objectName + "' in *" + path);
    if (!validName(name))
        return failed("invalid attribute path *" + path);
    if (name == "class" || name == "contains")
        return failed("*" + path + " is not a value (use the hierarchy calls)");
    const expr::Value *current = attribute(it->second, name);
    if (!current && m_sensors && m_sensors->provides(objectName, name))
        return failed("*" + path + " is a sensor: it cannot be written");
    if (current && *current == value && it->second.values.count(name))
        return succeeded();
    expr::Value before = current ? *current : expr::Value{};
    it->second.values[name] = value;
    record(ChangeKind::SetValue, path, std::move(before), std::move(value));
    return succeeded();
}

const expr::Value *KnowledgeBase::attribute(const ObjectDef &object, std::string_view name) const {
    auto own = object.values.find(name);
    if (own != object.values.end())
        return &own->second;
    for (const ClassDef *c = findClass(object.className); c; c = findClass(c->parent)) {
        auto inherited = c->defaults.find(name);
        if (inherited != c->defaults.end())
            return &inherited->second;
    }
    return nullptr;
}

// The object a path `OBJECT.NAME` starts with, and NAME; nullptr for a variable's path or
// an unknown object.
const ObjectDef *KnowledgeBase::objectOf(std::string_view path, std::string_view &name) const {
    std::size_t dot = path.find('.');
    if (dot == std::string_view::npos)
        return nullptr;
    auto it = m_objects.find(path.substr(0, dot));
    if (it == m_objects.end())
        return nullptr;
    name = path.substr(dot + 1);
    return &it->second;
}

std::optional<expr::Value> KnowledgeBase::read(const std::string &path) const {
    bool fromSensor = false;
    return read(path, fromSensor);
}

std::optional<expr::Value> KnowledgeBase::read(const std::string &path, bool &fromSensor) const {
    fromSensor = false;
    if (path.find('.') == std::string::npos) {
        auto it = m_variables.find(path);
        if (it == m_variables.end())
            return std::nullopt;
        return it->second;
    }
    std::string_view name;
    const ObjectDef *object = objectOf(path, name);
    if (!object)
        return std::nullopt;
    if (const expr::Value *v = attribute(*object, name))
        return *v;
    if (!m_sensors)
        return std::nullopt;
    std::optional<expr::Value> sensed = m_sensors->sense(object->name, std::string(name));
    fromSensor = sensed.has_value();
    return sensed;
}

Result<expr::Value> KnowledgeBase::acquire(const std::string &path) const {
    if (std::optional<expr::Value> v = read(path))
        return Result<expr::Value>::success(std::move(*v));
    std::size_t dot = path.find('.');
    if (dot != std::string::npos && !m_objects.count(path.substr(0, dot)))
        return Result<expr::Value>::failure("no object '" + path.substr(0, dot) + "' for *" + path);
    return Result<expr::Value>::failure("no value for *" + path);
}

bool KnowledgeBase::isSensor(const std::string &path) const {
    std::string_view name;
    const ObjectDef *object = objectOf(path, name);
    return object && m_sensors && !attribute(*object, name)
           && m_sensors->provides(object->name, std::string(name));
}

Status KnowledgeBase::addFact(const Fact &fact) {
    if (!validName(fact.relation))
        return failed("invalid relation name '" + fact.relation + "'");
    auto [it, added] = m_facts.emplace(factKey(fact), fact);
    if (added)
        record(ChangeKind::AddFact, factText(fact), {}, {});
    return succeeded();
}

Status KnowledgeBase::delFact(const Fact &fact) {
    if (m_facts.erase(factKey(fact)))
        record(ChangeKind::DelFact, factText(fact), {}, {});
    return succeeded();
}

std::optional<bool> KnowledgeBase::holds(const std::string &relation,
                                         const std::vector<expr::Value> &args) const {
    return hasFact(Fact{relation, args});
}

std::vector<Change> KnowledgeBase::historyOf(const std::string &subject) const {
    std::vector<Change> changes;
    for (const Change &c : m_history)
        if (c.subject == subject)
            changes.push_back(c);
    return changes;
}

void KnowledgeBase::clearHistory() {
    m_history.clear();
}

void KnowledgeBase::setHistoryCapacity(std::size_t capacity) {
    m_historyCapacity = capacity;
    while (m_historyCapacity && m_history.size() > m_historyCapacity)
        m_history.pop_front();
}

void KnowledgeBase::addObserver(KbObserver *observer) {
    m_observers.push_back(observer);
}

void KnowledgeBase::removeObserver(KbObserver *observer) {
    m_observers.erase(std::remove(m_observers.begin(), m_observers.end(), observer),
                      m_observers.end());
}

bool KnowledgeBase::sameContent(const KnowledgeBase &other) const {
    return m_classes == other.m_classes && m_objects == other.m_objects && m_facts == other.m_facts
           && m_variables == other.m_variables;
}

void KnowledgeBase::record(ChangeKind kind,
                           std::string subject,
                           expr::Value before,
                           expr::Value after) {
    m_history.push_back(
        Change{m_time, kind, std::move(subject), std::move(before), std::move(after)});
    if (m_historyCapacity && m_history.size() > m_historyCapacity)
        m_history.pop_front();
    // Copies: an observer may change the knowledge base (and so the history and the
    // observers) while it is told.
    std::vector<KbObserver *> observers = m_observers;
    const Change change = m_history.back();
    for (KbObserver *observer : observers)
        observer->changed(change);
}

} // namespace yalta::kb
