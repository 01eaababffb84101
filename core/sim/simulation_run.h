#pragma once

#include "exec/interpreter.h"
#include "kb/inference_engine.h"
#include "kb/world_file.h"
#include "lang/action_classes.h"
#include "respond/plan_responder.h"
#include "script/scripted_environment.h"
#include "sim/decision_log.h"
#include "sim/sim_options.h"
#include "sim/simulation_result.h"
#include "sim/timeline.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace yalta::sim {

// One simulated execution (report §2.1.3): the interpreter against a symbolic world, the
// knowledge base and the inference engine, with no geometry and no robot. It answers the
// plan's outputs as the controller does (preconditions, conditions, values, effects), ends
// each atomic action after its simulated duration on an event-driven clock, and takes the
// script's lines first. Alternatives the script does not answer, and durations in
// exploration, are drawn from the decision log. Used once, by Simulator::run.
class SimulationRun {
public:
    SimulationRun(std::shared_ptr<lang::Program> program,
                  kb::WorldFile world,
                  const script::EnvironmentScript *script,
                  const SimOptions &options,
                  DecisionLog &decisions);
    ~SimulationRun();
    SimulationRun(const SimulationRun &) = delete;
    SimulationRun &operator=(const SimulationRun &) = delete;

    // Runs to completion, a trap, a stall or a limit; an error is the script's
    // ("LINE:COL: message").
    Result<SimulationResult> run();
    // How many decisions were made before the execution's fate was sealed: any execution
    // that makes these same first choices ends the same way.
    std::size_t decisiveChoices() const { return m_decisive; }

private:
    struct Running {
        const lang::ClassDecl *cls = nullptr;
        double endsAt = 0.0;
        double remaining = 0.0; // stopped: what is left of its duration, for back
    };

    void route(const exec::Signal &output);
    void answerAction(const exec::Signal &output);
    void alarm(const exec::Signal &output);
    void alternative(const exec::Signal &output);
    void handle(const std::vector<kb::ControlRequest> &requests);
    void scheduleEnds();
    bool somethingElseScheduled() const;
    void answer(double time, exec::Signal signal);
    std::vector<exec::Signal> takeDue();
    std::optional<double> nextTime() const;
    void trap(std::string why, std::size_t decisive);
    SimulationResult finish(SimOutcome outcome, std::string detail);

    std::shared_ptr<lang::Program> m_program;
    kb::WorldFile m_world;
    const SimOptions &m_options;
    DecisionLog &m_decisions;
    kb::InferenceEngine m_inference;
    respond::PlanResponder m_responder;
    lang::ActionClasses m_classes;
    Timeline m_timeline;
    exec::Interpreter m_interpreter;
    exec::Reaction m_reaction; // the last reaction, kept for the room of its vectors
    std::optional<script::ScriptedEnvironment> m_script;

    double m_time = 0.0;
    long long m_step = 0;
    std::multimap<std::pair<double, long long>, exec::Signal> m_answers; // the simulator's
    long long m_order = 0;
    std::map<std::string, Running> m_running; // atomic actions whose end it schedules
    std::vector<std::string> m_startedNow;    // started this reaction, duration still open
    std::map<std::string, long long> m_branches;
    // Actions whose failed check is recorded, its alarm still to come: the decisions made
    // before that check.
    std::map<std::string, std::size_t> m_failureRecorded;
    std::optional<std::string> m_trapped;
    std::optional<std::string> m_error;
    std::size_t m_decisive = 0;
};

} // namespace yalta::sim
