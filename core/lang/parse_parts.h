#pragma once

// The parse functions shared by parser.cpp, term_parser.cpp and expr_parser.cpp. Each
// function that reads a list is called on its '(' and consumes the whole list, reporting
// and skipping what it cannot read, so that the caller can always go on.

#include "lang/declarations.h"
#include "lang/expr.h"
#include "lang/plan_node.h"
#include "lang/token_cursor.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace yalta::lang::detail {

// EXPR (language.md §4)
std::optional<Expr> parseExpr(TokenCursor &cursor);
// EFFECT ::= (add (REL EXPR ...)) | (del ...) | (set *PATH EXPR) | (alarm "m") | (stop)
//          | (end) | (backup ACTION) | (interrupt)
std::optional<Effect> parseEffect(TokenCursor &cursor);
// EFFECT ... up to the end of the enclosing list
std::vector<Effect> parseEffectList(TokenCursor &cursor);
// (P EXPR)
std::optional<Binding> parseBinding(TokenCursor &cursor, std::string_view what);
// (rule NAME (when EXPR) (then EFFECT ...)), the cursor past "rule"
std::optional<Rule>
parseRuleBody(TokenCursor &cursor, const TokenCursor::Frame &frame, SourcePos pos);

// S ::= (seq Instruction ...); a single instruction is accepted and wrapped in a seq.
// Action names and alternative numbers may be dotted instance paths: a checkpoint names
// the actions of a running composite so (semantics.md §8); elsewhere the checker finds
// no such action.
std::optional<Node> parseBranch(TokenCursor &cursor);
std::optional<Node> parseInstruction(TokenCursor &cursor);
bool isInstructionKeyword(std::string_view head);
// The rest of an instruction whose '(' and keyword were read (the plan form reads them
// to tell its optional (params ...) from its term).
std::optional<Node> parseInstructionBody(TokenCursor &cursor,
                                         const TokenCursor::Frame &frame,
                                         std::string_view head,
                                         SourcePos pos,
                                         Comments comments);
// Splices nested seqs into their parent (fmt's canonical shape; not in a checkpoint).
void flattenSeqs(Node &seq);

} // namespace yalta::lang::detail
