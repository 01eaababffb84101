#pragma once

#include <string>
#include <vector>

namespace yalta::lang {

// A place in a source text: 1-based line and column, columns counted in code points.
// The default (0, 0) means "no place" (a node built by the editor, not read from text).
struct SourcePos {
    int line = 0;
    int column = 0;

    bool known() const { return line > 0; }
    bool same(const SourcePos &other) const { return line == other.line && column == other.column; }
    bool operator<(const SourcePos &other) const {
        return line != other.line ? line < other.line : column < other.column;
    }
    // Places never distinguish two syntax trees: `parse(fmt(x)) == parse(x)` must hold
    // although fmt moves text around, so every defaulted equality of the AST ignores them.
    // Use same() to compare places.
    bool operator==(const SourcePos &) const { return true; }
};

// The comment lines a form carries, each with its leading ';', printed above the form.
using Comments = std::vector<std::string>;

// A name as written, with its place: a declared name or a reference to one.
struct Name {
    std::string text;
    SourcePos pos;

    bool operator==(const Name &other) const { return text == other.text; }
};

} // namespace yalta::lang
