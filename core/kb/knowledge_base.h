#pragma once

#include "expr/data_source.h"
#include "kb/change.h"
#include "kb/class_def.h"
#include "kb/fact.h"
#include "kb/kb_observer.h"
#include "kb/object_def.h"
#include "kb/sensor_source.h"
#include "util/result.h"

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace yalta::kb {

// The knowledge base of control.md §1: an object store with classes (single inheritance,
// default attributes), instances, the `contains` hierarchy, facts, variables and sensors.
// Paths name its values: `battery` is a variable, `bras1.position` an attribute of bras1
// (its own, else its class's, else a parent class's), and a path neither answers is asked
// of the sensor source. Every change is applied at once, stamped with the current
// simulated time in the history, and sent to the observers. Owned by the controller;
// the world and the inference engine hold references to it.
class KnowledgeBase : public expr::DataSource {
public:
    KnowledgeBase() = default;
    KnowledgeBase(const KnowledgeBase &) = delete;
    KnowledgeBase &operator=(const KnowledgeBase &) = delete;
    KnowledgeBase(KnowledgeBase &&) = default;
    KnowledgeBase &operator=(KnowledgeBase &&) = default;

    // The simulated time that stamps the next changes.
    void setTime(double time) { m_time = time; }
    double time() const { return m_time; }

    // Classes. A class can be destroyed only when no class or object uses it.
    Status defineClass(const std::string &name, const std::string &parent, Attributes defaults);
    Status destroyClass(const std::string &name);
    const ClassDef *findClass(const std::string &name) const;
    const std::map<std::string, ClassDef> &classes() const { return m_classes; }
    // Whether object's class is className or inherits from it.
    bool isA(const std::string &object, const std::string &className) const;

    // Objects. An object can be destroyed only when it contains nothing; it leaves its
    // container.
    Status createObject(const std::string &name, const std::string &className, Attributes values);
    Status destroyObject(const std::string &name);
    const ObjectDef *findObject(const std::string &name) const;
    std::vector<std::string> objectNames() const; // sorted
    // Calls f(const ObjectDef &) for every object, in no particular order (no sorting:
    // the world's clearance sensor walks every body).
    template<class F>
    void forEachObject(F &&f) const {
        for (const auto &entry : m_objects)
            f(entry.second);
    }
    std::size_t objectCount() const { return m_objects.size(); }

    // The `contains` hierarchy: each object is in at most one container, without cycles.
    // An empty container takes child out of its container.
    Status setContainer(const std::string &child, const std::string &container);
    bool isInside(const std::string &object, const std::string &ancestor) const;

    // Values by path. Writing a variable creates it; writing an attribute needs the object;
    // a sensor cannot be written. Writing the value a path already has changes nothing.
    Status setValue(const std::string &path, expr::Value value);
    std::optional<expr::Value> read(const std::string &path) const override;
    // The same, telling whether the sensor source answered (the value changes with time).
    std::optional<expr::Value> read(const std::string &path, bool &fromSensor) const;
    // A read with the reason when there is no value (Qval, control.md §1).
    Result<expr::Value> acquire(const std::string &path) const;
    // Whether path is answered by the sensor source (its value changes with time).
    bool isSensor(const std::string &path) const;
    const Attributes &variables() const { return m_variables; }

    // Facts. Adding a fact that holds, or deleting one that does not, changes nothing.
    Status addFact(const Fact &fact);
    Status delFact(const Fact &fact);
    bool hasFact(const Fact &fact) const { return m_facts.count(factKey(fact)) > 0; }
    std::optional<bool> holds(const std::string &relation,
                              const std::vector<expr::Value> &args) const override;
    const std::map<std::string, Fact> &facts() const { return m_facts; }

    // The sensor source (the world), not owned; nullptr removes it.
    void setSensorSource(const SensorSource *source) { m_sensors = source; }

    // History: the oldest changes are dropped beyond the capacity (0: unbounded).
    const std::deque<Change> &history() const { return m_history; }
    std::vector<Change> historyOf(const std::string &subject) const;
    void setHistoryCapacity(std::size_t capacity);
    void clearHistory();

    // Observers are not owned and must outlive their registration.
    void addObserver(KbObserver *observer);
    void removeObserver(KbObserver *observer);

    // Same classes, objects, facts and variables (time, history and observers aside).
    bool sameContent(const KnowledgeBase &other) const;

private:
    void record(ChangeKind kind, std::string subject, expr::Value before, expr::Value after);
    // Hashes std::string and std::string_view alike, so that finding an object by a part
    // of a path copies nothing (reads are the hot path of the inference engine).
    struct NameHash {
        using is_transparent = void;
        std::size_t operator()(std::string_view name) const {
            return std::hash<std::string_view>{}(name);
        }
    };

    const expr::Value *attribute(const ObjectDef &object, std::string_view name) const;
    const ObjectDef *objectOf(std::string_view path, std::string_view &name) const;

    double m_time = 0.0;
    std::map<std::string, ClassDef> m_classes;
    std::unordered_map<std::string, ObjectDef, NameHash, std::equal_to<>> m_objects;
    std::map<std::string, Fact> m_facts; // by factKey
    Attributes m_variables;
    const SensorSource *m_sensors = nullptr;
    std::deque<Change> m_history;
    std::size_t m_historyCapacity = 0;
    std::vector<KbObserver *> m_observers;
};

} // namespace yalta::kb
