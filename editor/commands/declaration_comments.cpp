#include "editor/commands/declaration_comments.h"

#include <algorithm>
#include <type_traits>

namespace yalta::editor::commands {

namespace {

// The fragment's declaration of that kind, given to f; f is not called when there is
// none. Written once for const and mutable fragments.
template<class P, class F>
void withDeclaration(P &fragment, DeclarationKind kind, F &&f) {
    const auto first = [&f](auto &list) {
        if (!list.empty())
            f(list.front());
    };
    switch (kind) {
    case DeclarationKind::Relation:
        first(fragment.relations);
        return;
    case DeclarationKind::Event:
        first(fragment.events);
        return;
    case DeclarationKind::Condition:
        first(fragment.conditions);
        return;
    case DeclarationKind::Class:
        first(fragment.classes);
        return;
    case DeclarationKind::Instance:
        first(fragment.actions);
        return;
    case DeclarationKind::Sync:
        first(fragment.syncs);
        return;
    case DeclarationKind::Rule:
        first(fragment.rules);
        return;
    }
}

bool hasClause(const lang::ClassDecl &cls, lang::ClassClause clause) {
    switch (clause) {
    case lang::ClassClause::Kind:
        return cls.kind.has_value();
    case lang::ClassClause::Params:
        return !cls.params.empty();
    case lang::ClassClause::Duration:
        return cls.duration.has_value();
    case lang::ClassClause::Mode:
        return cls.mode.has_value();
    case lang::ClassClause::Primitive:
        return cls.primitive.has_value();
    case lang::ClassClause::Pre:
        return !cls.pre.empty();
    case lang::ClassClause::Effects:
        return !cls.effects.empty();
    case lang::ClassClause::Body:
        return cls.body.has_value();
    case lang::ClassClause::Count:
        break;
    }
    return false;
}

template<class L>
bool anyCommented(const L &list) {
    return std::any_of(list.begin(), list.end(),
                       [](const auto &item) { return !item.comments.empty(); });
}

bool hasComments(const lang::Node &node) {
    return !node.comments.leading().empty() || !node.comments.trailing().empty()
           || anyCommented(node.guards)
           || std::any_of(node.children.begin(), node.children.end(),
                          [](const lang::Node &child) { return hasComments(child); });
}

template<class D>
bool hasComments(const D &decl) {
    return !decl.comments.empty();
}

bool hasComments(const lang::ClassDecl &cls) {
    return !cls.comments.empty() || !cls.trailing.empty()
           || std::any_of(cls.clauseComments.begin(), cls.clauseComments.end(),
                          [](const lang::Comments &lines) { return !lines.empty(); })
           || anyCommented(cls.rules) || anyCommented(cls.actions) || anyCommented(cls.syncs)
           || (cls.body && hasComments(*cls.body));
}

// The comments of a term where `to` has the shape of `from`: same kind, then child by
// child as far as both go.
void copyNodeComments(const lang::Node &from, lang::Node &to) {
    if (from.kind != to.kind)
        return;
    to.comments = from.comments;
    for (std::size_t i = 0; i < std::min(from.guards.size(), to.guards.size()); ++i)
        to.guards[i].comments = from.guards[i].comments;
    for (std::size_t i = 0; i < std::min(from.children.size(), to.children.size()); ++i)
        copyNodeComments(from.children[i], to.children[i]);
}

template<class L>
void copyByName(const L &from, L &to) {
    for (auto &item : to)
        for (const auto &old : from)
            if (old.name.text == item.name.text)
                item.comments = old.comments;
}

template<class D>
void copyDeclarationComments(const D &from, D &to) {
    to.comments = from.comments;
}

void copyDeclarationComments(const lang::ClassDecl &from, lang::ClassDecl &to) {
    to.comments = from.comments;
    to.trailing = from.trailing;
    to.clauseComments = from.clauseComments;
    copyByName(from.rules, to.rules);
    copyByName(from.actions, to.actions);
    copyByName(from.syncs, to.syncs);
    if (from.body && to.body)
        copyNodeComments(*from.body, *to.body);
    keepCommentsOfMissingClauses(to);
}

void dropNodeComments(lang::Node &node) {
    node.comments = lang::CommentBox{};
    for (lang::Guard &guard : node.guards)
        guard.comments.clear();
    for (lang::Node &child : node.children)
        dropNodeComments(child);
}

template<class D>
void dropDeclarationComments(D &decl) {
    decl.comments.clear();
}

void dropDeclarationComments(lang::ClassDecl &cls) {
    cls.comments.clear();
    cls.trailing.clear();
    for (lang::Comments &lines : cls.clauseComments)
        lines.clear();
    for (lang::Rule &rule : cls.rules)
        rule.comments.clear();
    for (lang::ActionDecl &action : cls.actions)
        action.comments.clear();
    for (lang::SyncDecl &sync : cls.syncs)
        sync.comments.clear();
    if (cls.body)
        dropNodeComments(*cls.body);
}

} // namespace

bool carriesComments(const lang::Program &fragment, DeclarationKind kind) {
    bool found = !fragment.trailing.empty();
    withDeclaration(fragment, kind,
                    [&found](const auto &decl) { found = found || hasComments(decl); });
    return found;
}

void copyComments(const lang::Program &from, lang::Program &to, DeclarationKind kind) {
    withDeclaration(from, kind, [&](const auto &old) {
        withDeclaration(to, kind, [&](auto &decl) {
            if constexpr (std::is_same_v<std::decay_t<decltype(old)>, std::decay_t<decltype(decl)>>)
                copyDeclarationComments(old, decl);
        });
    });
}

void attachTrailingComments(lang::Program &fragment, DeclarationKind kind) {
    withDeclaration(fragment, kind, [&fragment](auto &decl) {
        decl.comments.insert(decl.comments.end(), fragment.trailing.begin(),
                             fragment.trailing.end());
        fragment.trailing.clear();
    });
}

void dropComments(lang::Program &fragment, DeclarationKind kind) {
    fragment.trailing.clear();
    withDeclaration(fragment, kind, [](auto &decl) { dropDeclarationComments(decl); });
}

void keepCommentsOfMissingClauses(lang::ClassDecl &cls) {
    for (int c = 0; c < static_cast<int>(lang::ClassClause::Count); ++c) {
        lang::Comments &lines = cls.clauseComments[c];
        if (lines.empty() || hasClause(cls, static_cast<lang::ClassClause>(c)))
            continue;
        cls.trailing.insert(cls.trailing.end(), lines.begin(), lines.end());
        lines.clear();
    }
}

} // namespace yalta::editor::commands
