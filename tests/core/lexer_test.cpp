#include "lang/lexer.h"

#include <gtest/gtest.h>
#include <vector>

using namespace yalta::lang;

namespace {

struct Lexed {
    std::vector<Token> tokens;
    Diagnostics diagnostics;
    std::vector<SourceComment> comments;
};

Lexed lex(std::string_view text) {
    Lexed out;
    Lexer lexer(text, out.diagnostics);
    for (Token t = lexer.next(); t.kind != TokenKind::End; t = lexer.next())
        out.tokens.push_back(t);
    out.comments = lexer.comments();
    return out;
}

void expectAt(const Token &t, TokenKind kind, int line, int column) {
    EXPECT_EQ(t.kind, kind) << "token '" << t.text << "'";
    EXPECT_EQ(t.pos.line, line) << "token '" << t.text << "'";
    EXPECT_EQ(t.pos.column, column) << "token '" << t.text << "'";
}

} // namespace

TEST(Lexer, positionsOfEveryTokenKind) {
    Lexed l = lex("(act ActAtom a1)\n  12 -3 0.25 1e-3 \"s\" *bras1.position <= ; note\n)");
    ASSERT_TRUE(l.diagnostics.empty());
    ASSERT_EQ(l.tokens.size(), 13u);
    expectAt(l.tokens[0], TokenKind::Open, 1, 1);
    expectAt(l.tokens[1], TokenKind::Symbol, 1, 2);
    expectAt(l.tokens[2], TokenKind::Symbol, 1, 6);
    expectAt(l.tokens[3], TokenKind::Symbol, 1, 14);
    expectAt(l.tokens[4], TokenKind::Close, 1, 16);
    expectAt(l.tokens[5], TokenKind::Number, 2, 3);
    expectAt(l.tokens[6], TokenKind::Number, 2, 6);
    expectAt(l.tokens[7], TokenKind::Number, 2, 9);
    expectAt(l.tokens[8], TokenKind::Number, 2, 14);
    expectAt(l.tokens[9], TokenKind::String, 2, 19);
    expectAt(l.tokens[10], TokenKind::DataRef, 2, 23);
    expectAt(l.tokens[11], TokenKind::Symbol, 2, 39);
    expectAt(l.tokens[12], TokenKind::Close, 3, 1);
    EXPECT_DOUBLE_EQ(l.tokens[6].number, -3.0);
    EXPECT_DOUBLE_EQ(l.tokens[8].number, 0.001);
    EXPECT_EQ(l.tokens[10].text, "bras1.position");
    ASSERT_EQ(l.comments.size(), 1u);
    EXPECT_EQ(l.comments[0].text, "; note");
    EXPECT_EQ(l.comments[0].pos.line, 2);
    EXPECT_EQ(l.comments[0].pos.column, 42);
}

TEST(Lexer, columnsCountCodePointsNotBytes) {
    Lexed l = lex("\"où\" é");
    ASSERT_EQ(l.tokens.size(), 1u);
    EXPECT_EQ(l.tokens[0].value, "où");
    ASSERT_EQ(l.diagnostics.size(), 1u);
    EXPECT_EQ(l.diagnostics[0].pos.column, 6); // the quote, o, ù, quote, blank: é is the 6th
    EXPECT_NE(l.diagnostics[0].message.find("unexpected"), std::string::npos);
}

TEST(Lexer, stringEscapes) {
    Lexed l = lex(R"("a\"b\\c\nd\te")");
    ASSERT_TRUE(l.diagnostics.empty());
    ASSERT_EQ(l.tokens.size(), 1u);
    EXPECT_EQ(l.tokens[0].value, "a\"b\\c\nd\te");
}

TEST(Lexer, unknownEscapeIsReportedAtTheBackslash) {
    Lexed l = lex(R"(  "a\qb")");
    ASSERT_EQ(l.diagnostics.size(), 1u);
    EXPECT_EQ(l.diagnostics[0].pos.column, 5);
    EXPECT_NE(l.diagnostics[0].message.find("unknown escape '\\q'"), std::string::npos);
}

TEST(Lexer, unterminatedStringIsReportedAtItsStart) {
    Lexed l = lex("(event e\n  \"open door)\n");
    ASSERT_EQ(l.diagnostics.size(), 1u);
    EXPECT_EQ(l.diagnostics[0].message, "unterminated string");
    EXPECT_EQ(l.diagnostics[0].pos.line, 2);
    EXPECT_EQ(l.diagnostics[0].pos.column, 3);
}

TEST(Lexer, malformedAndOutOfRangeNumbers) {
    Lexed l = lex("1.2.3 12abc 1e999 +3 .5");
    ASSERT_EQ(l.diagnostics.size(), 5u);
    EXPECT_NE(l.diagnostics[0].message.find("malformed number '1.2.3'"), std::string::npos);
    EXPECT_NE(l.diagnostics[1].message.find("malformed number '12abc'"), std::string::npos);
    EXPECT_NE(l.diagnostics[2].message.find("number out of range '1e999'"), std::string::npos);
    EXPECT_EQ(l.diagnostics[2].pos.column, 13);
    for (const Token &t : l.tokens)
        EXPECT_TRUE(t.malformed);
}

TEST(Lexer, nulByteAndInvalidUtf8) {
    std::string text = std::string("(a") + '\0' + "b) ; x\xff\n\"\xc3\x28\"";
    Lexed l = lex(text);
    ASSERT_EQ(l.diagnostics.size(), 3u);
    EXPECT_EQ(l.diagnostics[0].message, "NUL byte in the text");
    EXPECT_EQ(l.diagnostics[0].pos.column, 3);
    EXPECT_EQ(l.diagnostics[1].message, "invalid UTF-8 byte 0xFF");
    EXPECT_EQ(l.diagnostics[1].pos.line, 1);
    EXPECT_EQ(l.diagnostics[2].message, "invalid UTF-8 byte 0xC3");
    EXPECT_EQ(l.diagnostics[2].pos.line, 2);
    // The NUL separates tokens: a and b are both read.
    ASSERT_GE(l.tokens.size(), 4u);
    EXPECT_EQ(l.tokens[1].text, "a");
    EXPECT_EQ(l.tokens[2].text, "b");
}

TEST(Lexer, overlongAndSurrogateEncodingsAreInvalid) {
    Lexed overlong = lex("\"\xc0\xaf\"");
    ASSERT_FALSE(overlong.diagnostics.empty());
    Lexed surrogate = lex("\"\xed\xa0\x80\"");
    ASSERT_FALSE(surrogate.diagnostics.empty());
    Lexed fine = lex("\"\xf0\x9f\xa4\x96\"");
    EXPECT_TRUE(fine.diagnostics.empty());
}

TEST(Lexer, operatorsAndDataReferences) {
    Lexed l = lex("+ - * / < <= = != >= > *x *a.b.c");
    ASSERT_TRUE(l.diagnostics.empty());
    ASSERT_EQ(l.tokens.size(), 12u);
    for (int i = 0; i < 10; ++i)
        EXPECT_EQ(l.tokens[static_cast<std::size_t>(i)].kind, TokenKind::Symbol);
    EXPECT_EQ(l.tokens[10].kind, TokenKind::DataRef);
    EXPECT_EQ(l.tokens[11].text, "a.b.c");
    Lexed bad = lex("*1 *a.");
    EXPECT_EQ(bad.diagnostics.size(), 2u);
}

TEST(Lexer, manyBadAtomsDoNotExhaustTheStack) {
    std::string text;
    for (int i = 0; i < 200000; ++i)
        text += "@ ";
    Lexed l = lex(text);
    EXPECT_EQ(l.diagnostics.size(), 200000u);
    EXPECT_TRUE(l.tokens.empty());
}

TEST(Lexer, aControlCharacterIsPartOfAnAtomAndTheLexerMovesOn) {
    Lexed l = lex("\x08\x08 (a\x01b)");
    ASSERT_EQ(l.diagnostics.size(), 2u);
    EXPECT_NE(l.diagnostics[0].message.find("unexpected"), std::string::npos);
    EXPECT_EQ(l.tokens.size(), 2u); // the parentheses; both atoms were malformed
}

TEST(Lexer, listsAheadCountsTheListsLeftInTheEnclosingListSkippingStringsAndComments) {
    const std::string text = "(seq (a) (b \"(\" (c)) ; (not a list\n (d \"\\\")\") ) (e)";
    Diagnostics diagnostics;
    Lexer lexer(text, diagnostics);
    lexer.next(); // (
    lexer.next(); // seq
    Token first = lexer.next(); // the '(' of (a)
    ASSERT_EQ(first.kind, TokenKind::Open);
    EXPECT_EQ(lexer.listsAhead(first), 3u); // (a) (b ...) (d ...); (e) is outside the seq
    Token a = lexer.next(); // a
    EXPECT_EQ(lexer.listsAhead(a), 0u);
    Token end;
    EXPECT_EQ(lexer.listsAhead(end), 0u); // not a token of this text
}
