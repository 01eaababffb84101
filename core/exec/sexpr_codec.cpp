#include "exec/sexpr_codec.h"

#include <cmath>

namespace yalta::exec {

using lang::SExpr;

SExpr symbolExpr(std::string text) {
    SExpr e;
    e.kind = SExpr::Kind::Symbol;
    e.text = std::move(text);
    return e;
}

SExpr stringExpr(std::string text) {
    SExpr e;
    e.kind = SExpr::Kind::String;
    e.text = std::move(text);
    return e;
}

SExpr numberExpr(double number) {
    SExpr e;
    e.kind = SExpr::Kind::Number;
    e.number = number;
    return e;
}

SExpr listExpr(std::vector<SExpr> items) {
    SExpr e;
    e.items = std::move(items);
    return e;
}

SExpr formExpr(const char *head, std::vector<SExpr> items) {
    items.insert(items.begin(), symbolExpr(head));
    return listExpr(std::move(items));
}

std::string placeOf(const SExpr &expr) {
    return std::to_string(expr.pos.line) + ":" + std::to_string(expr.pos.column) + ": ";
}

bool isForm(const SExpr &expr, const char *head) {
    return expr.kind == SExpr::Kind::List && !expr.items.empty()
           && expr.items.front().kind == SExpr::Kind::Symbol && expr.items.front().text == head;
}

Result<std::string> atomText(const SExpr &expr, const char *what) {
    if (expr.kind == SExpr::Kind::Symbol || expr.kind == SExpr::Kind::String)
        return Result<std::string>::success(expr.text);
    return Result<std::string>::failure(placeOf(expr) + "expected " + what);
}

Result<double> numberOf(const SExpr &expr, const char *what) {
    if (expr.kind == SExpr::Kind::Number)
        return Result<double>::success(expr.number);
    return Result<double>::failure(placeOf(expr) + "expected " + what + " (a number)");
}

Result<long long> integerOf(const SExpr &expr, const char *what) {
    // Within ±2^53, so that the double the lexer read is the integer written.
    if (expr.kind == SExpr::Kind::Number && expr.number == std::floor(expr.number)
        && std::fabs(expr.number) <= 9007199254740992.0)
        return Result<long long>::success(static_cast<long long>(expr.number));
    return Result<long long>::failure(placeOf(expr) + "expected " + what + " (an integer)");
}

SExpr valueExpr(const expr::Value &value) {
    struct Visitor {
        SExpr operator()(std::monostate) const { return symbolExpr("null"); }
        SExpr operator()(bool b) const { return symbolExpr(b ? "true" : "false"); }
        SExpr operator()(double d) const {
            // The printer writes inf but no NaN: a symbol keeps it readable.
            return std::isnan(d) ? symbolExpr("nan") : numberExpr(d);
        }
        SExpr operator()(const std::string &s) const { return stringExpr(s); }
        SExpr operator()(const expr::Vec3 &v) const {
            return formExpr("vec", {numberExpr(v.x), numberExpr(v.y), numberExpr(v.z)});
        }
    };
    return std::visit(Visitor{}, value);
}

Result<expr::Value> valueFromExpr(const SExpr &expr) {
    using R = Result<expr::Value>;
    switch (expr.kind) {
    case SExpr::Kind::Number:
        return R::success(expr.number);
    case SExpr::Kind::String:
        return R::success(expr.text);
    case SExpr::Kind::Symbol:
        if (expr.text == "true" || expr.text == "false")
            return R::success(expr.text == "true");
        if (expr.text == "null")
            return R::success(expr::Value{});
        if (expr.text == "nan")
            return R::success(std::nan(""));
        if (expr.text == "inf" || expr.text == "-inf")
            return R::success(expr.text == "inf" ? INFINITY : -INFINITY);
        break;
    case SExpr::Kind::List:
        if (isForm(expr, "vec") && expr.items.size() == 4) {
            expr::Vec3 v;
            double *parts[] = {&v.x, &v.y, &v.z};
            for (std::size_t i = 0; i < 3; ++i) {
                Result<double> n = numberOf(expr.items[i + 1], "a coordinate");
                if (!n)
                    return R::failure(n.error());
                *parts[i] = n.value();
            }
            return R::success(v);
        }
        break;
    case SExpr::Kind::DataRef:
        break;
    }
    return R::failure(placeOf(expr)
                      + "expected a value (a number, a string, true, false, null or (vec X Y Z))");
}

SExpr paramsExpr(const expr::Params &params) {
    std::vector<SExpr> items;
    for (const expr::Param &p : params)
        items.push_back(listExpr({symbolExpr(p.name), valueExpr(p.value)}));
    return listExpr(std::move(items));
}

Result<expr::Params> paramsFromExpr(const SExpr &expr) {
    using R = Result<expr::Params>;
    if (expr.kind != SExpr::Kind::List)
        return R::failure(placeOf(expr) + "expected a list of (NAME VALUE)");
    expr::Params params;
    for (const SExpr &item : expr.items) {
        if (item.kind != SExpr::Kind::List || item.items.size() != 2)
            return R::failure(placeOf(item) + "expected (NAME VALUE)");
        Result<std::string> name = atomText(item.items[0], "a parameter name");
        if (!name)
            return R::failure(name.error());
        Result<expr::Value> value = valueFromExpr(item.items[1]);
        if (!value)
            return R::failure(value.error());
        params.push_back({name.value(), value.value()});
    }
    return R::success(std::move(params));
}

SExpr signalExpr(const Signal &signal) {
    std::vector<SExpr> items{symbolExpr(signalName(signal.kind)), stringExpr(signal.subject)};
    switch (signal.kind) {
    case SignalKind::Ralt:
        items.push_back(numberExpr(static_cast<double>(signal.branch)));
        break;
    case SignalKind::Rval:
        items.push_back(valueExpr(signal.value));
        break;
    default:
        items.push_back(stringExpr(signal.word));
    }
    if (signal.params)
        items.push_back(formExpr("params", {paramsExpr(*signal.params)}));
    if (signal.reason)
        items.push_back(formExpr("reason", {stringExpr(*signal.reason)}));
    return listExpr(std::move(items));
}

Result<Signal> signalFromExpr(const SExpr &expr) {
    using R = Result<Signal>;
    if (expr.kind != SExpr::Kind::List || expr.items.size() < 3
        || expr.items[0].kind != SExpr::Kind::Symbol)
        return R::failure(placeOf(expr) + "expected a signal (NAME SUBJECT WORD ...)");
    std::optional<SignalKind> kind = signalKindFromName(expr.items[0].text);
    if (!kind)
        return R::failure(placeOf(expr.items[0]) + "unknown signal '" + expr.items[0].text + "'");
    Signal signal;
    signal.kind = *kind;
    Result<std::string> subject = atomText(expr.items[1], "the signal's subject");
    if (!subject)
        return R::failure(subject.error());
    signal.subject = subject.value();
    const SExpr &third = expr.items[2];
    if (signal.kind == SignalKind::Ralt) {
        Result<long long> branch = integerOf(third, "a branch number");
        if (!branch)
            return R::failure(branch.error());
        signal.branch = branch.value();
    } else if (signal.kind == SignalKind::Rval) {
        Result<expr::Value> value = valueFromExpr(third);
        if (!value)
            return R::failure(value.error());
        signal.value = value.value();
    } else {
        Result<std::string> word = atomText(third, "the signal's word");
        if (!word)
            return R::failure(word.error());
        signal.word = word.value();
    }
    for (std::size_t i = 3; i < expr.items.size(); ++i) {
        const SExpr &extra = expr.items[i];
        if (isForm(extra, "params") && extra.items.size() == 2) {
            Result<expr::Params> params = paramsFromExpr(extra.items[1]);
            if (!params)
                return R::failure(params.error());
            signal.params = params.value();
        } else if (isForm(extra, "reason") && extra.items.size() == 2) {
            Result<std::string> reason = atomText(extra.items[1], "a reason");
            if (!reason)
                return R::failure(reason.error());
            signal.reason = reason.value();
        } else {
            return R::failure(placeOf(extra) + "expected (params ...) or (reason TEXT)");
        }
    }
    return R::success(std::move(signal));
}

} // namespace yalta::exec
