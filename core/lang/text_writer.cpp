#include "lang/text_writer.h"

namespace yalta::lang {

const Comments TextWriter::kNoComments;

void TextWriter::emit(std::string_view text) {
    m_out.append(text);
    for (char c : text) {
        if (c == '\n') {
            m_column = 0;
            ++m_line;
        }
        else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80)
            ++m_column;
    }
}

void TextWriter::newLine(int indent) {
    // A blank line never carries trailing spaces.
    m_out += '\n';
    m_out.append(static_cast<std::size_t>(indent), ' ');
    m_column = indent;
    ++m_line;
}

void TextWriter::separate() {
    if (!m_first)
        emit(" ");
}

void TextWriter::atom(std::string_view text, SourcePos *place) {
    switch (m_mode) {
    case Mode::Measure:
        if (overBudget())
            return;
        for (char c : text)
            if ((static_cast<unsigned char>(c) & 0xC0) != 0x80)
                ++m_measured;
        if (!m_first)
            ++m_measured;
        m_first = false;
        return;
    case Mode::Flat:
        separate();
        mark(place);
        emit(text);
        m_first = false;
        return;
    case Mode::Broken:
        m_nextIsLast = false;
        if (m_lined)
            newLine(m_indent);
        else
            separate();
        mark(place);
        emit(text);
        m_first = false;
        return;
    }
}

void TextWriter::comments(const Comments &lines) {
    if (lines.empty())
        return;
    if (m_mode == Mode::Measure) {
        m_measured = m_budget + 1;
        return;
    }
    // Flat mode is only entered after a measure that saw no comment.
    for (const std::string &line : lines) {
        newLine(m_indent);
        emit(line);
    }
    m_lined = true;
}

void TextWriter::closingComments(const Comments &lines) {
    if (lines.empty())
        return;
    if (m_anyForm)
        emit("\n\n");
    m_anyForm = true;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i > 0)
            emit("\n");
        emit(lines[i]);
    }
}

std::string TextWriter::finish() {
    if (!m_out.empty())
        m_out += '\n';
    return std::move(m_out);
}

} // namespace yalta::lang
