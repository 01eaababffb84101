#include "editor/class_field_text.h"

#include "editor/commands/declaration_comments.h"
#include "editor/large_stack_call.h"
#include "lang/parser.h"
#include "lang/printer.h"
#include "lang/program.h"

namespace yalta::editor {

namespace {

const char *keyword(ClassField field) {
    switch (field) {
    case ClassField::Kind:
        return "kind";
    case ClassField::Params:
        return "params";
    case ClassField::Duration:
        return "duration";
    case ClassField::Mode:
        return "mode";
    case ClassField::Primitive:
        return "primitive";
    case ClassField::Pre:
        return "pre";
    case ClassField::Rules:
        return "";
    case ClassField::Effects:
        return "effects";
    }
    return "";
}

void copyField(const lang::ClassDecl &from, lang::ClassDecl &to, ClassField field) {
    switch (field) {
    case ClassField::Kind:
        to.kind = from.kind;
        break;
    case ClassField::Params:
        to.params = from.params;
        break;
    case ClassField::Duration:
        to.duration = from.duration;
        break;
    case ClassField::Mode:
        to.mode = from.mode;
        break;
    case ClassField::Primitive:
        to.primitive = from.primitive;
        break;
    case ClassField::Pre:
        to.pre = from.pre;
        break;
    case ClassField::Rules:
        to.rules = from.rules;
        break;
    case ClassField::Effects:
        to.effects = from.effects;
        break;
    }
}

// The clause a field edits; Count for the rules, which are no single clause.
lang::ClassClause clauseOf(ClassField field) {
    switch (field) {
    case ClassField::Kind:
        return lang::ClassClause::Kind;
    case ClassField::Params:
        return lang::ClassClause::Params;
    case ClassField::Duration:
        return lang::ClassClause::Duration;
    case ClassField::Mode:
        return lang::ClassClause::Mode;
    case ClassField::Primitive:
        return lang::ClassClause::Primitive;
    case ClassField::Pre:
        return lang::ClassClause::Pre;
    case ClassField::Rules:
        return lang::ClassClause::Count;
    case ClassField::Effects:
        return lang::ClassClause::Effects;
    }
    return lang::ClassClause::Count;
}

// The class with its name, a kind, and that one field of cls: what the field's text is
// cut out of, and what a parsed field must print as.
// Comments are left out: a field shows on one line, and the comments of what it replaces
// are carried over by withClassField().
lang::ClassDecl fieldOnly(const lang::ClassDecl &cls, ClassField field) {
    lang::ClassDecl probe;
    probe.name = cls.name;
    probe.kind = lang::ClassKind::Atomic;
    copyField(cls, probe, field);
    for (lang::Rule &rule : probe.rules)
        rule.comments.clear();
    return probe;
}

std::string printClass(const lang::ClassDecl &cls) {
    lang::Program program;
    program.classes.push_back(cls);
    return lang::print(program);
}

// The class as printed without any comment: what a typed field is compared by.
std::string printBare(const lang::ClassDecl &cls) {
    lang::Program program;
    program.classes.push_back(cls);
    commands::dropComments(program, commands::DeclarationKind::Class);
    return lang::print(program);
}

// The printer breaks long forms over indented lines; strings hold no raw line break, so
// each break and its indent can become one space.
std::string oneLine(const std::string &text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\n') {
            out += text[i];
            continue;
        }
        while (i + 1 < text.size() && text[i + 1] == ' ')
            ++i;
        out += ' ';
    }
    return out;
}

std::string trimmed(const std::string &text) {
    const std::size_t first = text.find_first_not_of(" \t\n");
    if (first == std::string::npos)
        return {};
    return text.substr(first, text.find_last_not_of(" \t\n") - first + 1);
}

} // namespace

std::string classFieldText(const lang::ClassDecl &cls, ClassField field) {
    if (field == ClassField::Kind)
        return cls.kind ? lang::classKindName(*cls.kind) : std::string();
    const std::string printed = oneLine(printClass(fieldOnly(cls, field)));
    const std::string kindClause = "(kind atomic)";
    const std::size_t start = printed.find(kindClause);
    const std::size_t end = printed.rfind(')');
    if (start == std::string::npos || end == std::string::npos)
        return {};
    std::string clause =
        trimmed(printed.substr(start + kindClause.size(), end - start - kindClause.size()));
    const std::string open = std::string("(") + keyword(field);
    if (field != ClassField::Rules && clause.size() > open.size()
        && clause.compare(0, open.size(), open) == 0)
        clause = trimmed(clause.substr(open.size(), clause.size() - open.size() - 1));
    return clause;
}

Result<lang::ClassDecl>
withClassField(const lang::ClassDecl &cls, ClassField field, const std::string &text) {
    const std::string content = trimmed(text);
    lang::ClassDecl result = cls;
    if (content.empty()) {
        if (field == ClassField::Kind)
            return Result<lang::ClassDecl>::failure("a class needs a kind");
        copyField(lang::ClassDecl{}, result, field);
        commands::keepCommentsOfMissingClauses(result);
        return Result<lang::ClassDecl>::success(std::move(result));
    }
    // The field's text goes on a line of its own: a comment in it cannot hide the
    // parentheses that close the frame.
    std::string source = "(class " + cls.name.text + " (kind ";
    if (field == ClassField::Kind)
        source += "\n" + content + "\n))";
    else if (field == ClassField::Rules)
        source += "atomic)\n" + content + "\n)";
    else
        source += std::string("atomic) (") + keyword(field) + "\n" + content + "\n))";
    lang::ParseResult parsed = onLargeStack([&source] { return lang::parse(source); });
    if (parsed.refused || !parsed.diagnostics.empty()) {
        const lang::Diagnostic &first = parsed.diagnostics.front();
        return Result<lang::ClassDecl>::failure("line " + std::to_string(first.pos.line - 1)
                                                + ", column " + std::to_string(first.pos.column)
                                                + ": " + first.message);
    }
    const lang::Program &program = parsed.program;
    if (program.classes.size() != 1 || !program.actions.empty() || !program.relations.empty()
        || !program.events.empty() || !program.conditions.empty() || !program.syncs.empty()
        || !program.rules.empty() || program.plan)
        return Result<lang::ClassDecl>::failure("the text closes the class: check its "
                                                "parentheses");
    const lang::ClassDecl &read = program.classes.front();
    lang::ClassDecl expected = fieldOnly(read, field);
    if (field == ClassField::Kind)
        expected.kind = read.kind;
    if (printBare(expected) != printBare(read))
        return Result<lang::ClassDecl>::failure(std::string("write only the ")
                                                + (field == ClassField::Rules
                                                       ? "(rule ...) forms"
                                                       : std::string(keyword(field)) + " clause"));
    copyField(read, result, field);
    // Comments typed after the field's content (the parser keeps them for the class's
    // closing parenthesis) replace the clause's; untyped, the clause keeps its own. A rule
    // keeps the comments above it under its name unless the text gives it some.
    if (!read.trailing.empty()) {
        if (field != ClassField::Rules)
            result.clauseComments[static_cast<int>(clauseOf(field))] = read.trailing;
        else if (!result.rules.empty())
            result.rules.back().comments.insert(result.rules.back().comments.end(),
                                                read.trailing.begin(), read.trailing.end());
    }
    for (lang::Rule &rule : result.rules)
        for (const lang::Rule &old : cls.rules)
            if (old.name.text == rule.name.text && rule.comments.empty())
                rule.comments = old.comments;
    commands::keepCommentsOfMissingClauses(result);
    if (result.kind == lang::ClassKind::Composite && !result.body)
        result.body = lang::Node::seq({lang::Node{}});
    return Result<lang::ClassDecl>::success(std::move(result));
}

} // namespace yalta::editor
