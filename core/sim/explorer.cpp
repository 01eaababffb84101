#include "sim/explorer.h"

namespace yalta::sim {

Result<ExploreResult> Explorer::explore() const {
    ExploreResult result;
    std::vector<int> prefix;
    for (;;) {
        if (m_cancel && m_cancel->load()) {
            result.cancelled = true;
            return Result<ExploreResult>::success(std::move(result));
        }
        if (result.executions >= m_budget) {
            result.budgetExhausted = true;
            return Result<ExploreResult>::success(std::move(result));
        }
        Result<Execution> run = m_simulator.run(prefix);
        if (!run)
            return Result<ExploreResult>::failure(run.error());
        Execution execution = std::move(run).value();
        ++result.executions;
        if (execution.result.completed()) {
            result.found = true;
            result.shown = std::move(execution);
            return Result<ExploreResult>::success(std::move(result));
        }
        const std::vector<Decision> &made = execution.decisions;
        std::size_t decisive = std::min(execution.decisive, made.size());
        result.failures.push_back({std::vector<Decision>(made.begin(), made.begin() + decisive),
                                   execution.result.outcome, execution.result.detail});
        if (result.executions == 1)
            result.shown = execution;
        if (execution.result.outcome == SimOutcome::Limit) {
            result.limitReached = true;
            return Result<ExploreResult>::success(std::move(result));
        }
        // The choices after the decisive ones cannot change this end: backtrack to the
        // deepest decisive choice that has an option left.
        std::size_t depth = decisive;
        while (depth > 0 && made[depth - 1].chosen + 1 >= made[depth - 1].options)
            --depth;
        if (depth == 0)
            return Result<ExploreResult>::success(std::move(result)); // searched through
        prefix.clear();
        for (std::size_t i = 0; i + 1 < depth; ++i)
            prefix.push_back(made[i].chosen);
        prefix.push_back(made[depth - 1].chosen + 1);
    }
}

} // namespace yalta::sim
