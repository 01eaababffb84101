#pragma once

#include "lang/diagnostic.h"
#include "lang/source_pos.h"

#include <string>
#include <string_view>
#include <vector>

namespace yalta::lang {

enum class TokenKind { Open, Close, Symbol, Number, String, DataRef, End };

// One token of language.md §1. `text` views the source (for a DataRef, the path after
// '*'); a String's value, escapes resolved, is in `value`.
struct Token {
    TokenKind kind = TokenKind::End;
    SourcePos pos;
    std::string_view text;
    double number = 0.0;
    std::string value;
    // A malformed or out-of-range number, already reported: it stands in its place so
    // that the parser reports nothing more about it.
    bool malformed = false;
};

struct SourceComment {
    SourcePos pos;
    std::string text; // from ';' to the end of the line, trailing blanks removed
};

// Splits a `.yalta` text into tokens, one at a time, so that reading a file never holds
// more than one token beside the syntax tree. Lexical errors (a NUL byte, invalid UTF-8,
// a malformed or out-of-range number, an unterminated string, an unknown escape, a
// stray character) go to the diagnostics and the token is skipped; the comments it
// passes are kept in order for the parser to attach.
class Lexer {
public:
    Lexer(std::string_view text, Diagnostics &diagnostics);

    Token next();
    // The same into a token kept from one call to the next (its value's room reused).
    void next(Token &token);
    const std::vector<SourceComment> &comments() const { return m_comments; }
    // The place just past the last character: where an unclosed list is reported.
    SourcePos endPos() const { return m_endPos; }
    // An unterminated string ran to the end: the lists it swallowed are not unclosed.
    bool sawUnterminatedString() const { return m_unterminated; }
    // How many lists open directly inside the list being read, counted from `token` (one
    // of this text's) up to the ')' that closes that list, strings and comments skipped as
    // next() skips them. A raw scan, for sizing a long list's children once; a malformed
    // text only makes the count a poorer guess.
    std::size_t listsAhead(const Token &token) const;

private:
    bool atEnd() const { return m_offset >= m_text.size(); }
    unsigned char peekByte(std::size_t ahead = 0) const;
    void advanceByte();
    bool skipCodePoint(); // validates one UTF-8 sequence; false (and an error) if invalid
    void skipBlanksAndComments();
    void readComment();
    void readString(Token &token);
    bool readAtom(Token &token); // false when the atom was malformed (and reported)
    void error(SourcePos pos, std::string message);

    std::string_view m_text;
    Diagnostics &m_diagnostics;
    std::vector<SourceComment> m_comments;
    std::size_t m_offset = 0;
    int m_line = 1;
    int m_column = 1;
    SourcePos m_endPos;
    bool m_unterminated = false;
};

} // namespace yalta::lang
