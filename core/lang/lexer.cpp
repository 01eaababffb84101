#include "lang/lexer.h"

#include <charconv>
#include <cstdio>
#include <functional>

namespace yalta::lang {

namespace {

bool isDelimiter(unsigned char c) {
    return c == '(' || c == ')' || c == '"' || c == ';' || c == ' ' || c == '\t' || c == '\n'
           || c == '\r' || c == '\f' || c == '\v' || c == '\0';
}

bool isSymbolStart(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}

bool isSymbolChar(char c) {
    return isSymbolStart(c) || (c >= '0' && c <= '9') || c == '.' || c == '-';
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

bool isIdentifier(std::string_view s) {
    if (s.empty() || !isSymbolStart(s[0]))
        return false;
    for (char c : s)
        if (!isSymbolChar(c))
            return false;
    return true;
}

bool isOperator(std::string_view s) {
    return s == "+" || s == "-" || s == "*" || s == "/" || s == "<" || s == "<=" || s == "="
           || s == "!=" || s == ">=" || s == ">";
}

// -?[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?
bool isWellFormedNumber(std::string_view s) {
    std::size_t i = 0;
    auto digits = [&] {
        std::size_t start = i;
        while (i < s.size() && isDigit(s[i]))
            ++i;
        return i > start;
    };
    if (i < s.size() && s[i] == '-')
        ++i;
    if (!digits())
        return false;
    if (i < s.size() && s[i] == '.') {
        ++i;
        if (!digits())
            return false;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-'))
            ++i;
        if (!digits())
            return false;
    }
    return i == s.size();
}

bool looksNumeric(std::string_view s) {
    if (s.empty())
        return false;
    if (isDigit(s[0]))
        return true;
    return s.size() > 1 && (s[0] == '-' || s[0] == '+' || s[0] == '.') && isDigit(s[1]);
}

std::string quoted(std::string_view s) {
    constexpr std::size_t kShown = 40;
    std::string shown(s.substr(0, kShown));
    if (s.size() > kShown)
        shown += "...";
    return "'" + shown + "'";
}

} // namespace

Lexer::Lexer(std::string_view text, Diagnostics &diagnostics)
    : m_text(text)
    , m_diagnostics(diagnostics) {
    // A UTF-8 byte order mark is not text.
    if (m_text.substr(0, 3) == "\xEF\xBB\xBF")
        m_offset = 3;
}

unsigned char Lexer::peekByte(std::size_t ahead) const {
    std::size_t at = m_offset + ahead;
    return at < m_text.size() ? static_cast<unsigned char>(m_text[at]) : 0;
}

void Lexer::advanceByte() {
    unsigned char c = static_cast<unsigned char>(m_text[m_offset++]);
    if (c == '\n') {
        ++m_line;
        m_column = 1;
    } else if ((c & 0xC0) != 0x80) {
        ++m_column; // columns count code points: continuation bytes add nothing
    }
}

void Lexer::error(SourcePos pos, std::string message) {
    m_diagnostics.push_back({Severity::Error, pos, std::move(message)});
}

bool Lexer::skipCodePoint() {
    SourcePos pos{m_line, m_column};
    unsigned char lead = peekByte();
    if (lead < 0x80) {
        if (lead == 0) {
            error(pos, "NUL byte in the text");
            ++m_offset;
            ++m_column;
            return false;
        }
        advanceByte();
        return true;
    }
    int length = 0;
    unsigned minimum = 0;
    unsigned codePoint = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        minimum = 0x80;
        codePoint = lead & 0x1F;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        minimum = 0x800;
        codePoint = lead & 0x0F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        minimum = 0x10000;
        codePoint = lead & 0x07;
    }
    bool valid = length > 0 && m_offset + static_cast<std::size_t>(length) <= m_text.size();
    for (int k = 1; valid && k < length; ++k) {
        unsigned char c = peekByte(static_cast<std::size_t>(k));
        valid = (c & 0xC0) == 0x80;
        codePoint = (codePoint << 6) | (c & 0x3F);
    }
    valid = valid && codePoint >= minimum && codePoint <= 0x10FFFF
            && !(codePoint >= 0xD800 && codePoint <= 0xDFFF);
    if (!valid) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", lead);
        error(pos, std::string("invalid UTF-8 byte ") + hex);
        ++m_offset; // skip the one bad byte; the column still moves on by one character
        ++m_column;
        return false;
    }
    for (int k = 0; k < length; ++k)
        advanceByte();
    return true;
}

void Lexer::readComment() {
    SourcePos pos{m_line, m_column};
    std::size_t start = m_offset;
    while (!atEnd() && peekByte() != '\n')
        skipCodePoint();
    std::string_view text = m_text.substr(start, m_offset - start);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
        text.remove_suffix(1);
    std::string kept;
    kept.reserve(text.size());
    for (char c : text)
        if (c != '\0') // a NUL inside a comment was reported; it is not kept
            kept += c;
    m_comments.push_back({pos, std::move(kept)});
}

void Lexer::skipBlanksAndComments() {
    while (!atEnd()) {
        unsigned char c = peekByte();
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++m_offset;
            ++m_column;
        } else if (c == '\n') {
            ++m_offset;
            ++m_line;
            m_column = 1;
        } else if (c == ';')
            readComment();
        else if (c == '\0')
            skipCodePoint(); // reports the NUL byte; it then separates tokens like a blank
        else
            return;
    }
}

std::size_t Lexer::listsAhead(const Token &token) const {
    const std::less<const char *> before;
    if (before(token.text.data(), m_text.data())
        || before(m_text.data() + m_text.size(), token.text.data()))
        return 0; // not a token of this text (the end's, which views nothing)
    std::size_t lists = 0;
    int depth = 0;
    for (std::size_t at = static_cast<std::size_t>(token.text.data() - m_text.data());
         at < m_text.size(); ++at) {
        switch (m_text[at]) {
        case '(':
            lists += depth == 0 ? 1 : 0;
            ++depth;
            break;
        case ')':
            if (--depth < 0)
                return lists;
            break;
        case ';':
            at = m_text.find('\n', at);
            if (at == std::string_view::npos)
                return lists;
            break;
        case '"':
            while (++at < m_text.size() && m_text[at] != '"')
                at += m_text[at] == '\\' ? 1 : 0;
            break;
        default:
            break;
        }
    }
    return lists;
}

Token Lexer::next() {
    Token token;
    next(token);
    return token;
}

void Lexer::next(Token &token) {
    // A loop, not recursion: a text of a million bad atoms must not exhaust the stack.
    for (;;) {
        skipBlanksAndComments();
        token.kind = TokenKind::End;
        token.pos = {m_line, m_column};
        token.text = {};
        token.number = 0.0;
        token.value.clear();
        token.malformed = false;
        if (atEnd()) {
            m_endPos = token.pos;
            return;
        }
        unsigned char c = peekByte();
        if (c == '(' || c == ')') {
            token.kind = c == '(' ? TokenKind::Open : TokenKind::Close;
            token.text = m_text.substr(m_offset, 1);
            advanceByte();
            return;
        }
        if (c == '"') {
            readString(token);
            return;
        }
        if (readAtom(token))
            return;
    }
}

void Lexer::readString(Token &token) {
    token.kind = TokenKind::String;
    std::size_t start = m_offset;
    advanceByte(); // the opening quote
    for (;;) {
        if (atEnd()) {
            error(token.pos, "unterminated string");
            m_unterminated = true;
            token.text = m_text.substr(start);
            return;
        }
        unsigned char c = peekByte();
        if (c == '"') {
            advanceByte();
            break;
        }
        if (c == '\\') {
            SourcePos escapePos{m_line, m_column};
            advanceByte();
            if (atEnd())
                continue; // reported as unterminated on the next turn
            char e = static_cast<char>(peekByte());
            switch (e) {
            case '"':
                token.value += '"';
                break;
            case '\\':
                token.value += '\\';
                break;
            case 'n':
                token.value += '\n';
                break;
            case 't':
                token.value += '\t';
                break;
            default:
                error(escapePos, std::string("unknown escape '\\") + e + "' in string");
                break;
            }
            if (static_cast<unsigned char>(e) < 0x80 && e != '\0') {
                advanceByte();
            } else {
                skipCodePoint();
            }
            continue;
        }
        std::size_t before = m_offset;
        if (skipCodePoint())
            token.value.append(m_text.substr(before, m_offset - before));
    }
    token.text = m_text.substr(start, m_offset - start);
}

bool Lexer::readAtom(Token &token) {
    std::size_t start = m_offset;
    bool clean = true;
    // Atoms are ASCII but for mistakes: printable ASCII moves one column a byte, without
    // the UTF-8 decoding that anything else goes through.
    while (!atEnd()) {
        unsigned char c = peekByte();
        if (isDelimiter(c))
            break;
        if (c > ' ' && c < 0x7F) {
            ++m_offset;
            ++m_column;
        } else {
            clean = skipCodePoint() && clean; // a control character or a multi-byte one
        }
    }
    std::string_view text = m_text.substr(start, m_offset - start);
    token.text = text;
    if (!clean)
        return false; // the bad bytes were reported; the atom is dropped
    if (looksNumeric(text)) {
        if (!isWellFormedNumber(text)) {
            error(token.pos, "malformed number " + quoted(text));
            token.kind = TokenKind::Number;
            token.malformed = true;
            return true;
        }
        auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), token.number);
        if (ec != std::errc() || end != text.data() + text.size()) {
            error(token.pos, "number out of range " + quoted(text));
            token.kind = TokenKind::Number;
            token.malformed = true;
            token.number = 0.0;
            return true;
        }
        token.kind = TokenKind::Number;
        return true;
    }
    if (isIdentifier(text) || isOperator(text)) {
        token.kind = TokenKind::Symbol;
        return true;
    }
    if (text.size() > 1 && text[0] == '*') {
        std::string_view path = text.substr(1);
        if (isIdentifier(path) && path.back() != '.' && path.find("..") == std::string_view::npos) {
            token.kind = TokenKind::DataRef;
            token.text = path;
            return true;
        }
        error(token.pos, "malformed data reference " + quoted(text)
                             + " (expected '*' and a dotted path such as *bras1.position)");
        return false;
    }
    error(token.pos, "unexpected " + quoted(text));
    return false;
}

} // namespace yalta::lang
