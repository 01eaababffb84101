#pragma once

#include "lang/source_pos.h"

#include <string>
#include <string_view>

namespace yalta::lang {

// Lays out nested lists the way language.md §6 asks: a list stays on one line when it
// fits in the width and holds no comment; otherwise its leading atoms stay beside its
// opening parenthesis and every later item goes on its own line, two columns in.
//
// The printer describes each list once, as a function that calls atom() and list() for
// its items; the writer calls it up to three times — to measure it against the space
// left (stopping at the first character past it), to write it flat, or to write it
// broken — so the printer needs no layout code and printing stays linear in the text.
//
// An atom or a list may be given a place to fill: when it is written (not measured) the
// writer sets it to the line and column of its first character (the list's '('), which
// is where the reader would place it, so that the printer can report places as it prints.
class TextWriter {
public:
    explicit TextWriter(int width = 100)
        : m_width(width) {}

    void atom(std::string_view text, SourcePos *place = nullptr);
    // Says that the next item is the last of its list, so that its line also carries the
    // closing parentheses that follow it: they count against the width.
    void last() {
        if (m_mode == Mode::Broken)
            m_nextIsLast = true;
    }
    // Comment lines to stand above the next item (they force the enclosing list to break).
    void comments(const Comments &lines);

    template<class Body>
    void list(Body &&body, const Comments &trailing = kNoComments, SourcePos *place = nullptr);

    // A top-level form: separated from the previous one by a blank line.
    template<class Body>
    void form(const Comments &leading, Body &&body, const Comments &trailing = kNoComments);
    // Items written at the start of the text, outside any list (one plan-term node).
    template<class Body>
    void root(Body &&body) {
        m_mode = Mode::Broken;
        m_indent = 0;
        m_lined = false;
        m_first = true;
        body();
    }
    // Comments after the last form.
    void closingComments(const Comments &lines);

    std::string finish();

    static const Comments kNoComments;

private:
    enum class Mode { Measure, Flat, Broken };

    void emit(std::string_view text);
    void newLine(int indent);
    void separate();
    // The next character written is the first of what `place` places.
    void mark(SourcePos *place) const {
        if (place)
            *place = SourcePos{m_line, m_column + 1};
    }
    template<class Body>
    void layout(Body &&body, const Comments &trailing, int closersAfter, SourcePos *place);
    bool overBudget() const { return m_measured > m_budget; }

    int m_width;
    std::string m_out;
    int m_column = 0; // code points, as SourcePos counts them
    int m_line = 1;
    Mode m_mode = Mode::Broken;
    bool m_first = true;  // the next item is the first of its list: no space before it
    bool m_lined = false; // in a broken list: items now go on lines of their own
    int m_indent = 0;     // in a broken list: the column of its items' lines
    int m_measured = 0;
    int m_budget = 0;
    bool m_anyForm = false;
    bool m_nextIsLast = false;
    int m_closersForLast = 0; // in a broken list: the ')' that follow its last item
};

template<class Body>
void TextWriter::list(Body &&body, const Comments &trailing, SourcePos *place) {
    switch (m_mode) {
    case Mode::Measure:
        if (overBudget())
            return;
        if (!trailing.empty()) {
            m_measured = m_budget + 1;
            return;
        }
        m_measured += m_first ? 1 : 2;
        m_first = true;
        body();
        m_measured += 1;
        m_first = false;
        return;
    case Mode::Flat:
        separate();
        mark(place);
        emit("(");
        m_first = true;
        body();
        emit(")");
        m_first = false;
        return;
    case Mode::Broken: {
        int closersAfter = m_nextIsLast ? m_closersForLast : 0;
        m_nextIsLast = false;
        if (m_lined || !m_first) {
            newLine(m_indent);
            m_lined = true;
        }
        layout(body, trailing, closersAfter, place);
        return;
    }
    }
}

template<class Body>
void TextWriter::layout(Body &&body, const Comments &trailing, int closersAfter, SourcePos *place) {
    if (trailing.empty()) {
        m_mode = Mode::Measure;
        m_measured = 0;
        m_budget = m_width - m_column - closersAfter;
        m_first = true;
        body();
        bool fits = m_measured + 2 <= m_budget;
        m_mode = Mode::Flat;
        if (fits) {
            mark(place);
            emit("(");
            m_first = true;
            body();
            emit(")");
            m_first = false;
            m_mode = Mode::Broken;
            return;
        }
    }
    m_mode = Mode::Broken;
    int savedIndent = m_indent;
    bool savedLined = m_lined;
    int savedClosers = m_closersForLast;
    m_indent = m_column + 2;
    m_lined = false;
    m_closersForLast = trailing.empty() ? closersAfter + 1 : 0;
    mark(place);
    emit("(");
    m_first = true;
    body();
    for (const std::string &line : trailing) {
        newLine(m_indent);
        emit(line);
    }
    if (!trailing.empty())
        newLine(m_indent - 2);
    emit(")");
    m_indent = savedIndent;
    m_lined = savedLined;
    m_closersForLast = savedClosers;
    m_nextIsLast = false;
    m_first = false;
}

template<class Body>
void TextWriter::form(const Comments &leading, Body &&body, const Comments &trailing) {
    if (m_anyForm)
        emit("\n\n");
    m_anyForm = true;
    for (const std::string &line : leading) {
        emit(line);
        emit("\n");
    }
    m_mode = Mode::Broken;
    m_indent = 0;
    m_lined = false;
    m_first = true;
    m_nextIsLast = false;
    layout(body, trailing, 0, nullptr);
}

} // namespace yalta::lang
