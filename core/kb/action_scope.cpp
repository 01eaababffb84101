#include "kb/action_scope.h"

namespace yalta::kb {

namespace {

lang::Expr number(double d) {
    lang::Expr e;
    e.kind = lang::ExprKind::Number;
    e.number = d;
    return e;
}

// The literal expression that evaluates to value (a vector as `(vec x y z)`).
lang::Expr literal(const expr::Value &value) {
    lang::Expr e;
    if (const bool *b = std::get_if<bool>(&value)) {
        e.kind = lang::ExprKind::Boolean;
        e.boolean = *b;
    } else if (const double *d = std::get_if<double>(&value)) {
        e = number(*d);
    } else if (const std::string *s = std::get_if<std::string>(&value)) {
        e.kind = lang::ExprKind::String;
        e.text = *s;
    } else if (const expr::Vec3 *v = std::get_if<expr::Vec3>(&value)) {
        e.kind = lang::ExprKind::Call;
        e.text = "vec";
        e.args = {number(v->x), number(v->y), number(v->z)};
    }
    return e;
}

} // namespace

ActionScope::ActionScope(const expr::Params &params) {
    for (const expr::Param &p : params) {
        if (std::holds_alternative<std::monostate>(p.value))
            continue;
        m_literals.push_back(literal(p.value));
        m_scope.bind(p.name, &m_literals.back(), &m_empty);
    }
}

void ActionScope::bindExpr(const std::string &name, const lang::Expr *expr) {
    m_scope.bind(name, expr, &m_empty);
}

Result<expr::Value> ActionScope::evaluate(const lang::Expr &expr,
                                          const expr::DataSource &data) const {
    return expr::evaluate(expr, m_scope, data);
}

} // namespace yalta::kb
