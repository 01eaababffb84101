#include "sim/simulation_csv.h"

#include "expr/value.h"

namespace yalta::sim {

namespace {

std::string field(const std::string &text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

void line(std::string &out,
          const char *kind,
          const std::string &name,
          double start,
          double end,
          const std::string &detail) {
    out += kind;
    out += ',' + field(name) + ',' + expr::numberText(start) + ',' + expr::numberText(end) + ','
           + field(detail) + "\n";
}

} // namespace

std::string simulationCsv(const SimulationResult &result) {
    std::string out = "kind,name,start,end,detail\n";
    for (const ActionInterval &a : result.actions)
        line(out, "action", a.name, a.start, a.end, a.ended ? "" : "running");
    for (const FactTimeline &f : result.facts)
        for (const auto &[from, to] : f.spans)
            line(out, "fact", kb::factText(f.fact), from, to, "");
    for (const PreFailure &f : result.failures)
        line(out, "failure", f.action, f.time, f.time, f.pre);
    return out;
}

} // namespace yalta::sim
