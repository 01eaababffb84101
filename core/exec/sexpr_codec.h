#pragma once

// The checkpoint's context (semantics.md §8) is carried by `(checkpoint ...)` as generic
// S-expressions. These helpers build them and read them back, with a positioned error
// for anything malformed: a checkpoint is a file a person can edit.

#include "exec/signal.h"
#include "lang/declarations.h"
#include "util/result.h"

#include <string>
#include <vector>

namespace yalta::exec {

lang::SExpr symbolExpr(std::string text);
lang::SExpr stringExpr(std::string text);
lang::SExpr numberExpr(double number);
lang::SExpr listExpr(std::vector<lang::SExpr> items);
// (HEAD item ...)
lang::SExpr formExpr(const char *head, std::vector<lang::SExpr> items = {});

// A value: a number, a string, true/false/null, or (vec X Y Z).
lang::SExpr valueExpr(const expr::Value &value);
Result<expr::Value> valueFromExpr(const lang::SExpr &expr);
// Parameters: ((NAME VALUE) ...).
lang::SExpr paramsExpr(const expr::Params &params);
Result<expr::Params> paramsFromExpr(const lang::SExpr &expr);
// A signal: (Name SUBJECT WORD|BRANCH|VALUE [(params ...)] [(reason TEXT)]).
lang::SExpr signalExpr(const Signal &signal);
Result<Signal> signalFromExpr(const lang::SExpr &expr);

// Reading helpers; errors are "LINE:COL: message".
std::string placeOf(const lang::SExpr &expr);
bool isForm(const lang::SExpr &expr, const char *head);
// The text of a symbol or string atom.
Result<std::string> atomText(const lang::SExpr &expr, const char *what);
Result<double> numberOf(const lang::SExpr &expr, const char *what);
Result<long long> integerOf(const lang::SExpr &expr, const char *what);

} // namespace yalta::exec
