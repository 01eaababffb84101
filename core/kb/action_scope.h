#pragma once

#include "expr/data_source.h"
#include "expr/evaluator.h"
#include "expr/value.h"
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
    explicit ActionScope(const expr::Params &params);
    ActionScope(const ActionScope &) = delete;
    ActionScope &operator=(const ActionScope &) = delete;

    // Binds a parameter to an expression read in an empty scope (the plan's parameters).
    void bindExpr(const std::string &name, const lang::Expr *expr);

    Result<expr::Value> evaluate(const lang::Expr &expr, const expr::DataSource &data) const;
    const expr::EvalScope &scope() const { return m_scope; }

private:
    std::deque<lang::Expr> m_literals; // a deque: bound pointers stay valid as it grows
    expr::EvalScope m_scope;
    expr::EvalScope m_empty;
};

} // namespace yalta::kb
