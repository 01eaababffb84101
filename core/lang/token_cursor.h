#pragma once

#include "lang/diagnostic.h"
#include "lang/gathered_nodes.h"
#include "lang/lexer.h"
#include "lang/plan_node.h"
#include "lang/source_pos.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace yalta::lang {

// The parser's view of the token stream: one token of lookahead, list framing with
// error recovery, the nesting limit, and the comments waiting to be attached. Owned by
// one parse; the parse functions of parser.cpp, term_parser.cpp and expr_parser.cpp
// share it.
class TokenCursor {
public:
    // An open list: where its '(' stood and the depth inside it.
    struct Frame {
        SourcePos open;
        int depth = 0;
    };

    TokenCursor(std::string_view text, Diagnostics &diagnostics);

    const Token &token() const { return m_token; }
    TokenKind kind() const { return m_token.kind; }
    bool isSymbol(std::string_view text) const {
        return m_token.kind == TokenKind::Symbol && m_token.text == text;
    }
    bool atListEnd() const {
        return m_token.kind == TokenKind::Close || m_token.kind == TokenKind::End;
    }
    bool atAtom() const { return !atListEnd() && m_token.kind != TokenKind::Open; }
    void advance();

    // Consumes '(' (the caller checked it is there).
    Frame enter();
    // Expects the ')' closing `frame`; anything still inside is reported (context names
    // the list, e.g. "in 'relation'") and skipped. Reports an unclosed list at the end.
    void leave(const Frame &frame, std::string_view context);
    // Skips everything up to and including the ')' closing `frame`.
    void skipRest(const Frame &frame);
    // Skips the current item: an atom, or a whole list.
    void skipItem();

    void error(SourcePos pos, std::string message);
    void warning(SourcePos pos, std::string message);
    // "unexpected X" for the current token, with what was expected.
    void unexpected(std::string_view expected);
    std::string describeToken() const;

    // The comments before `pos` that no form has taken yet.
    Comments takeCommentsBefore(SourcePos pos);
    Comments takeAllComments();

    // Reads the next atom as a declared name: a symbol without '.' (unless dotted paths
    // are allowed, as for the instance paths of a checkpoint). Reports and skips anything
    // else. `what` says what the name is for ("class name").
    std::optional<Name> name(std::string_view what, bool allowDots = false);
    std::optional<long long> integer(std::string_view what, long long minimum, long long maximum);

    bool aborted() const { return m_aborted; }

    // The chunks in which the term parser gathers a list's children before moving them
    // into a vector of the exact size (GatheredNodes). They live as long as the parse.
    NodeChunks &nodeChunks() { return m_nodeChunks; }
    // How many lists follow, from the current token to the end of the list it is in.
    std::size_t listsLeftInList() const { return m_lexer.listsAhead(m_token); }
    // After a form that could not be closed was recovered from: the end of the file is
    // not reported again as unclosed.
    void suppressEndReport() { m_reportedEnd = true; }

private:
    Lexer m_lexer;
    Diagnostics &m_diagnostics;
    Token m_token;
    int m_depth = 0;
    bool m_aborted = false;
    bool m_reportedEnd = false;
    std::size_t m_commentCursor = 0;
    NodeChunks m_nodeChunks;
};

} // namespace yalta::lang
