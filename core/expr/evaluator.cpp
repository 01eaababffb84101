#include "expr/evaluator.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace yalta::expr {

namespace {

using lang::Expr;
using lang::ExprKind;

void addPath(std::vector<std::string> &paths, std::string path) {
    if (std::find(paths.begin(), paths.end(), path) == paths.end())
        paths.push_back(std::move(path));
}

// The object name an `attr`/`dist` argument stands for, when it can be known without
// reading the knowledge base.
std::optional<std::string> objectName(const Expr &e, const EvalScope &scope) {
    Result<Value> v = evaluate(e, scope, DataValues{});
    if (v && std::holds_alternative<std::string>(v.value()))
        return std::get<std::string>(v.value());
    return std::nullopt;
}

// The operators and functions left once logic, equality and vectors are handled: every
// other head names a relation.
bool isNumeric(const std::string &op) {
    static const char *const numeric[] = {"<", "<=", ">",   ">=",  "+",  "*",
                                          "-", "/",  "min", "max", "abs"};
    return std::any_of(std::begin(numeric), std::end(numeric),
                       [&](const char *n) { return op == n; });
}

Result<Value> fail(std::string message) {
    return Result<Value>::failure(std::move(message));
}

Result<double> number(const Value &v, const std::string &op) {
    if (const double *d = std::get_if<double>(&v))
        return Result<double>::success(*d);
    return Result<double>::failure("'" + op + "' needs a number, found " + typeName(v) + " "
                                   + valueText(v));
}

// The values received with Rval, as a data source that cannot answer relations.
class ReceivedValues : public DataSource {
public:
    explicit ReceivedValues(const DataValues &values)
        : m_values(values) {}

    std::optional<Value> read(const std::string &path) const override {
        auto it = m_values.find(path);
        if (it == m_values.end())
            return std::nullopt;
        return it->second;
    }
    std::optional<bool> holds(const std::string &, const std::vector<Value> &) const override {
        return std::nullopt;
    }

private:
    const DataValues &m_values;
};

class Evaluator {
public:
    Evaluator(const DataSource &data)
        : m_data(data) {}

    Result<Value> eval(const Expr &e, const EvalScope &scope) {
        switch (e.kind) {
        case ExprKind::Number:
            return Result<Value>::success(e.number);
        case ExprKind::String:
            return Result<Value>::success(e.text);
        case ExprKind::Boolean:
            return Result<Value>::success(e.boolean);
        case ExprKind::Param: {
            const EvalScope::Bound *b = scope.find(e.text);
            if (!b)
                return fail("unknown parameter '" + e.text + "'");
            return eval(*b->expr, *b->scope);
        }
        case ExprKind::DataRef:
            return data(e.text);
        case ExprKind::Call:
            return call(e, scope);
        }
        return fail("unknown expression");
    }

private:
    Result<Value> data(const std::string &path) {
        std::optional<Value> v = m_data.read(path);
        if (!v)
            return fail("no value for *" + path);
        return Result<Value>::success(std::move(*v));
    }

    Result<Vec3> position(const Expr &e, const EvalScope &scope, const std::string &op) {
        Result<Value> v = eval(e, scope);
        if (!v)
            return Result<Vec3>::failure(v.error());
        if (const Vec3 *p = std::get_if<Vec3>(&v.value()))
            return Result<Vec3>::success(*p);
        if (const std::string *name = std::get_if<std::string>(&v.value())) {
            Result<Value> at = data(*name + ".position");
            if (at && std::holds_alternative<Vec3>(at.value()))
                return Result<Vec3>::success(std::get<Vec3>(at.value()));
            return Result<Vec3>::failure("no position for '" + *name + "'");
        }
        return Result<Vec3>::failure("'" + op + "' needs a vector or an object name, found "
                                     + typeName(v.value()));
    }

    Result<Value> call(const Expr &e, const EvalScope &scope) {
        const std::string &op = e.text;
        if (op == "dist") {
            Result<Vec3> a = position(e.args[0], scope, op);
            Result<Vec3> b = a ? position(e.args[1], scope, op) : a;
            if (!a || !b)
                return fail(!a ? a.error() : b.error());
            Vec3 d{a.value().x - b.value().x, a.value().y - b.value().y, a.value().z - b.value().z};
            return Result<Value>::success(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
        }
        if (op == "attr") {
            std::optional<std::string> object = objectName(e.args[0], scope);
            std::optional<std::string> attribute = objectName(e.args[1], scope);
            if (!object || !attribute)
                return fail("'attr' needs an object name and an attribute name");
            return data(*object + "." + *attribute);
        }
        std::vector<Value> args;
        for (const Expr &arg : e.args) {
            Result<Value> v = eval(arg, scope);
            if (!v)
                return v;
            args.push_back(std::move(v).value());
        }
        if (op == "and" || op == "or" || op == "not") {
            std::vector<bool> truths;
            for (const Value &v : args) {
                if (!std::holds_alternative<bool>(v))
                    return fail("'" + op + "' needs a truth value, found " + typeName(v));
                truths.push_back(std::get<bool>(v));
            }
            if (op == "not")
                return Result<Value>::success(!truths[0]);
            bool all = std::all_of(truths.begin(), truths.end(), [](bool b) { return b; });
            bool any = std::any_of(truths.begin(), truths.end(), [](bool b) { return b; });
            return Result<Value>::success(op == "and" ? all : any);
        }
        if (op == "=" || op == "!=") {
            bool same = args[0] == args[1];
            return Result<Value>::success(op == "=" ? same : !same);
        }
        if (op == "vec" || op == "norm") {
            if (op == "norm") {
                const Vec3 *v = std::get_if<Vec3>(&args[0]);
                if (!v)
                    return fail("'norm' needs a vector, found " + std::string(typeName(args[0])));
                return Result<Value>::success(std::sqrt(v->x * v->x + v->y * v->y + v->z * v->z));
            }
            double xyz[3];
            for (int i = 0; i < 3; ++i) {
                Result<double> n = number(args[static_cast<std::size_t>(i)], op);
                if (!n)
                    return fail(n.error());
                xyz[i] = n.value();
            }
            return Result<Value>::success(Vec3{xyz[0], xyz[1], xyz[2]});
        }
        if (!isNumeric(op))
            return relation(op, args);
        std::vector<double> numbers;
        for (const Value &v : args) {
            Result<double> n = number(v, op);
            if (!n)
                return fail(n.error());
            numbers.push_back(n.value());
        }
        if (op == "<" || op == "<=" || op == ">" || op == ">=") {
            double a = numbers[0], b = numbers[1];
            bool r = op == "<" ? a < b : op == "<=" ? a <= b : op == ">" ? a > b : a >= b;
            return Result<Value>::success(r);
        }
        if (op == "+" || op == "*") {
            double r = op == "+" ? 0.0 : 1.0;
            for (double n : numbers)
                r = op == "+" ? r + n : r * n;
            return Result<Value>::success(r);
        }
        if (op == "-")
            return Result<Value>::success(numbers.size() == 1 ? -numbers[0]
                                                              : numbers[0] - numbers[1]);
        if (op == "/") {
            if (numbers[1] == 0.0)
                return fail("division by zero");
            return Result<Value>::success(numbers[0] / numbers[1]);
        }
        if (op == "min")
            return Result<Value>::success(*std::min_element(numbers.begin(), numbers.end()));
        if (op == "max")
            return Result<Value>::success(*std::max_element(numbers.begin(), numbers.end()));
        if (op == "abs")
            return Result<Value>::success(std::fabs(numbers[0]));
        return fail("unknown operator '" + op + "'");
    }

    // A declared relation: true iff the fact is in the knowledge base.
    Result<Value> relation(const std::string &op, const std::vector<Value> &args) {
        std::optional<bool> fact = m_data.holds(op, args);
        if (!fact)
            return fail("relation '" + op
                        + "' is answered by the knowledge base, not in a parameter");
        return Result<Value>::success(*fact);
    }

    const DataSource &m_data;
};

} // namespace

void collectDataPaths(const Expr &expr, const EvalScope &scope, std::vector<std::string> &paths) {
    switch (expr.kind) {
    case ExprKind::DataRef:
        addPath(paths, expr.text);
        return;
    case ExprKind::Param:
        if (const EvalScope::Bound *b = scope.find(expr.text))
            collectDataPaths(*b->expr, *b->scope, paths);
        return;
    case ExprKind::Call:
        if (expr.text == "attr" && expr.args.size() == 2) {
            std::optional<std::string> object = objectName(expr.args[0], scope);
            std::optional<std::string> attribute = objectName(expr.args[1], scope);
            if (object && attribute)
                addPath(paths, *object + "." + *attribute);
            return;
        }
        for (const Expr &arg : expr.args) {
            collectDataPaths(arg, scope, paths);
            if (expr.text == "dist")
                if (std::optional<std::string> object = objectName(arg, scope))
                    addPath(paths, *object + ".position");
        }
        return;
    default:
        return;
    }
}

Result<Value> evaluate(const Expr &expr, const EvalScope &scope, const DataValues &data) {
    ReceivedValues received(data);
    return Evaluator(received).eval(expr, scope);
}

Result<Value> evaluate(const Expr &expr, const EvalScope &scope, const DataSource &data) {
    return Evaluator(data).eval(expr, scope);
}

} // namespace yalta::expr
