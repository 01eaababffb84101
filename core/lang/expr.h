#pragma once

#include "lang/source_pos.h"

#include <string>
#include <vector>

namespace yalta::lang {

enum class ExprKind {
    Number,  // 12, -3, 0.25
    String,  // "bras1"
    Boolean, // true, false
    Param,   // a bare symbol: a parameter in scope
    DataRef, // *path: a knowledge-base value read at run time (report §3.3)
    Call,    // (HEAD ARG ...): an operator, a function or a declared relation
};

// An expression of language.md §4, as written. Plain data: the checker and the
// evaluators of later layers walk it.
struct Expr {
    ExprKind kind = ExprKind::Number;
    SourcePos pos;
    double number = 0.0;
    bool boolean = false;
    std::string text; // String: the value; Param: the name; DataRef: the path; Call: the head
    std::vector<Expr> args;

    bool operator==(const Expr &other) const = default;
};

enum class EffectKind { Add, Del, Set, Alarm, Stop, End, Backup, Interrupt };

// One effect of `effects` or of a rule's `then`.
struct Effect {
    EffectKind kind = EffectKind::Alarm;
    SourcePos pos;
    Expr expr;        // Add/Del: the fact, a Call; Set: the new value
    std::string text; // Set: the path; Alarm: the message; Backup: the action
    SourcePos textPos;

    bool operator==(const Effect &other) const = default;
};

const char *effectKeyword(EffectKind kind);

} // namespace yalta::lang
