#include "sim/simulation_result.h"

namespace yalta::sim {

const char *simOutcomeName(SimOutcome outcome) {
    switch (outcome) {
    case SimOutcome::Completed:
        return "completed";
    case SimOutcome::Trapped:
        return "trapped";
    case SimOutcome::Stalled:
        return "stalled";
    case SimOutcome::Limit:
        return "limit";
    }
    return "?";
}

} // namespace yalta::sim
