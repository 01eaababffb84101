#pragma once

#include "kb/kb_observer.h"
#include "kb/knowledge_base.h"
#include "sim/simulation_result.h"

#include <map>
#include <string>
#include <vector>

namespace yalta::sim {

// What one simulated execution records as it goes (report §2.1.2-§2.1.3): every action's
// interval, every fact's truth over time (it observes the knowledge base, so every change
// counts, whoever makes it: effects, rules), every precondition failure. Owned by the
// run; the knowledge base must outlive it.
class Timeline : public kb::KbObserver {
public:
    // The facts that hold already are true from the knowledge base's current time.
    explicit Timeline(kb::KnowledgeBase &kb);
    ~Timeline() override;
    Timeline(const Timeline &) = delete;
    Timeline &operator=(const Timeline &) = delete;

    void actionStarted(const std::string &path, double time);
    void actionEnded(const std::string &path, double time);
    bool isOpen(const std::string &path) const { return m_open.count(path) > 0; }
    void preFailed(PreFailure failure) { m_failures.push_back(std::move(failure)); }

    void changed(const kb::Change &change) override;

    // Closes what is still open at endTime and hands the records over.
    void finish(double endTime, SimulationResult &into);

private:
    void factBecameTrue(const kb::Fact &fact, double time);

    kb::KnowledgeBase &m_kb;
    std::vector<ActionInterval> m_actions;
    std::map<std::string, std::size_t> m_open; // action path -> its open interval
    std::vector<FactTimeline> m_facts;
    std::map<std::string, std::size_t> m_factIndex; // fact text -> its timeline
    std::map<std::string, double> m_trueSince;      // fact text -> start of its open span
    std::vector<PreFailure> m_failures;
};

} // namespace yalta::sim
