#pragma once

#include "exec/data_source.h"
#include "exec/evaluator.h"
#include "exec/value.h"
#include "lang/expr.h"
#include "util/result.h"

#include <deque>

namespace yalta::kb {

// The parameters of one action instance (or of the plan) as an evaluation scope over the
// knowledge base: each value becomes a literal expression the evaluator reads. A
// parameter whose value is null is left unbound, so an expression that uses it fails with
// "unknown parameter". Not copyable: the scope points into its own expressions.
class ActionScope {
public:
    ActionScope() = default;
    explicit ActionScope(const exec::Params &params);
    ActionScope(const ActionScope &) = delete;
    ActionScope &operator=(const ActionScope &) = delete;

    // Binds a parameter to an expression read in an empty scope (the plan's parameters).
    void bindExpr(const std::string &name, const lang::Expr *expr);

    Result<exec::Value> evaluate(const lang::Expr &expr, const exec::DataSource &data) const;
    const exec::EvalScope &scope() const { return m_scope; }

private:
    std::deque<lang::Expr> m_literals; // a deque: bound pointers stay valid as it grows
    exec::EvalScope m_scope;
    exec::EvalScope m_empty;
};

} // namespace yalta::kb
