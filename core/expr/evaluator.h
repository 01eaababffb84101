#pragma once

#include "expr/data_source.h"
#include "expr/value.h"
#include "lang/expr.h"
#include "util/result.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace yalta::expr {

// The parameters in force at a place of the plan (ρ's top set, semantics.md §1): each
// bound to its expression and the scope that expression is read in, so that a parameter
// bound to *sensor is read afresh at each use. Owned by the interpreter, one for the
// plan and one per running composite body.
class EvalScope {
public:
    struct Bound {
        std::string name;
        const lang::Expr *expr;
        const EvalScope *scope;
    };

    void bind(std::string name, const lang::Expr *expr, const EvalScope *in) {
        m_params.push_back({std::move(name), expr, in});
    }
    const Bound *find(const std::string &name) const {
        for (const Bound &b : m_params)
            if (b.name == name)
                return &b;
        return nullptr;
    }
    const std::vector<Bound> &params() const { return m_params; }

private:
    std::vector<Bound> m_params;
};

// Knowledge-base values received with Rval, by path.
using DataValues = std::unordered_map<std::string, Value>;

// Appends to `paths` the data paths that evaluating expr reads (through the parameters it
// names, too), each once, in order of first appearance (semantics.md §3.3). `attr` and
// `dist` of object names read paths too (NAME.ATTR, NAME.position).
void collectDataPaths(const lang::Expr &expr,
                      const EvalScope &scope,
                      std::vector<std::string> &paths);

// Evaluates expr; an error (a type mismatch, a division by zero, a relation, which only
// the knowledge base can answer) comes back as a message, never as a crash.
Result<Value> evaluate(const lang::Expr &expr, const EvalScope &scope, const DataValues &data);

// The same over any data source: the knowledge base answers relations through it too.
Result<Value> evaluate(const lang::Expr &expr, const EvalScope &scope, const DataSource &data);

} // namespace yalta::expr
