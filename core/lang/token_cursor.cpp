#include "lang/token_cursor.h"

#include "lang/parser.h"

#include <algorithm>
#include <cmath>

namespace yalta::lang {

TokenCursor::TokenCursor(std::string_view text, Diagnostics &diagnostics)
    : m_lexer(text, diagnostics)
    , m_diagnostics(diagnostics) {
    m_lexer.next(m_token);
}

void TokenCursor::advance() {
    if (m_aborted)
        return;
    if (m_token.kind == TokenKind::Open)
        ++m_depth;
    else if (m_token.kind == TokenKind::Close)
        --m_depth;
    else if (m_token.kind == TokenKind::End)
        return;
    m_lexer.next(m_token);
    if (m_token.kind == TokenKind::Open && m_depth + 1 > kMaxNesting) {
        // Stop reading here: the parse functions recurse once per level, so the limit
        // is what keeps a hostile file from exhausting the stack.
        error(m_token.pos, "nesting deeper than " + std::to_string(kMaxNesting)
                               + " levels: the file is refused");
        m_aborted = true;
        m_token.kind = TokenKind::End;
    }
}

TokenCursor::Frame TokenCursor::enter() {
    Frame frame{m_token.pos, m_depth + 1};
    advance();
    return frame;
}

void TokenCursor::leave(const Frame &frame, std::string_view context) {
    if (m_token.kind == TokenKind::Close && m_depth == frame.depth) {
        advance();
        return;
    }
    if (m_token.kind != TokenKind::End) {
        unexpected(std::string("')' to end the list ") + std::string(context));
    }
    skipRest(frame);
}

void TokenCursor::skipRest(const Frame &frame) {
    for (;;) {
        if (m_token.kind == TokenKind::End) {
            if (!m_aborted && !m_reportedEnd && !m_lexer.sawUnterminatedString()) {
                m_reportedEnd = true;
                error(m_lexer.endPos(),
                      "unexpected end of file: expected ')' (to close '(' at line "
                          + std::to_string(frame.open.line) + ")");
            }
            return;
        }
        if (m_token.kind == TokenKind::Close && m_depth == frame.depth) {
            advance();
            return;
        }
        advance();
    }
}

void TokenCursor::skipItem() {
    if (m_token.kind == TokenKind::Open) {
        Frame frame = enter();
        skipRest(frame);
    } else if (!atListEnd()) {
        advance();
    }
}

void TokenCursor::error(SourcePos pos, std::string message) {
    if (m_aborted)
        return; // after the nesting limit, what is left of the file is not read
    m_diagnostics.push_back({Severity::Error, pos, std::move(message)});
}

void TokenCursor::warning(SourcePos pos, std::string message) {
    m_diagnostics.push_back({Severity::Warning, pos, std::move(message)});
}

std::string TokenCursor::describeToken() const {
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on "'" + std::string at -O3.
    auto shown = [](std::string_view prefix, std::string_view text, std::string_view quote) {
        constexpr std::size_t kShown = 40;
        std::string out(prefix);
        out.append(text.substr(0, kShown));
        if (text.size() > kShown)
            out.append("...");
        out.append(quote);
        return out;
    };
    switch (m_token.kind) {
    case TokenKind::End:
        return "end of file";
    case TokenKind::Open:
        return "'('";
    case TokenKind::Close:
        return "')'";
    case TokenKind::DataRef:
        return shown("'*", m_token.text, "'");
    // The value, not the raw text: invalid bytes were dropped from it.
    case TokenKind::String:
        return shown("string \"", m_token.value, "\"");
    default:
        return shown("'", m_token.text, "'");
    }
}

void TokenCursor::unexpected(std::string_view expected) {
    if (m_token.kind == TokenKind::End && (m_aborted || m_reportedEnd))
        return;
    error(m_token.pos, "expected " + std::string(expected) + ", found " + describeToken());
}

Comments TokenCursor::takeCommentsBefore(SourcePos pos) {
    Comments taken;
    const auto &all = m_lexer.comments();
    while (m_commentCursor < all.size() && all[m_commentCursor].pos < pos)
        taken.push_back(all[m_commentCursor++].text);
    return taken;
}

Comments TokenCursor::takeAllComments() {
    return takeCommentsBefore({1 << 30, 0});
}

std::optional<Name> TokenCursor::name(std::string_view what, bool allowDots) {
    if (m_token.kind != TokenKind::Symbol) {
        unexpected(what);
        skipItem();
        return std::nullopt;
    }
    Name result{std::string(m_token.text), m_token.pos};
    char first = result.text.front();
    bool identifier =
        (first >= 'A' && first <= 'Z') || (first >= 'a' && first <= 'z') || first == '_';
    if (!identifier) {
        error(m_token.pos, "expected " + std::string(what) + ", found operator " + describeToken());
        advance();
        return std::nullopt;
    }
    // Names are short: a loop over their bytes beats a call to memchr.
    if (!allowDots && std::find(result.text.begin(), result.text.end(), '.') != result.text.end()) {
        error(m_token.pos, "a name cannot contain '.': " + describeToken()
                               + " (dots join instance and data paths)");
        advance();
        return std::nullopt;
    }
    advance();
    return result;
}

std::optional<long long>
TokenCursor::integer(std::string_view what, long long minimum, long long maximum) {
    if (m_token.kind != TokenKind::Number) {
        unexpected(what);
        skipItem();
        return std::nullopt;
    }
    double value = m_token.number;
    SourcePos pos = m_token.pos;
    std::string text(m_token.text);
    bool malformed = m_token.malformed;
    advance();
    if (malformed)
        return std::nullopt;
    if (value != std::floor(value) || text.find_first_of(".eE") != std::string::npos) {
        error(pos, "expected " + std::string(what) + " (an integer), found '" + text + "'");
        return std::nullopt;
    }
    if (value < static_cast<double>(minimum) || value > static_cast<double>(maximum)) {
        error(pos, "number out of range '" + text + "' for " + std::string(what) + " (from "
                       + std::to_string(minimum) + " to " + std::to_string(maximum) + ")");
        return std::nullopt;
    }
    return static_cast<long long>(value);
}

} // namespace yalta::lang
