#include "editor/commands/declaration_table.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace yalta::editor::commands {

namespace {

// The composite class named scope, or null. Written once for const and mutable programs.
template<class P>
auto *compositeScope(P &program, const std::string &scope) {
    decltype(&program.classes.front()) found = nullptr;
    for (auto &cls : program.classes)
        if (cls.name.text == scope && cls.kind == lang::ClassKind::Composite)
            found = &cls;
    return found;
}

// The scope's list of that kind; false when there is none (a scope that is no composite
// class, or any scope for a plan-wide rule). Written once for const and mutable programs.
template<class P, class F>
bool withList(P &program, DeclarationKind kind, const std::string &scope, F &&f) {
    if (kind == DeclarationKind::Instance || kind == DeclarationKind::Sync) {
        if (scope.empty()) {
            if (kind == DeclarationKind::Instance)
                f(program.actions);
            else
                f(program.syncs);
            return true;
        }
        auto *cls = compositeScope(program, scope);
        if (!cls)
            return false;
        if (kind == DeclarationKind::Instance)
            f(cls->actions);
        else
            f(cls->syncs);
        return true;
    }
    if (!scope.empty())
        return false;
    switch (kind) {
    case DeclarationKind::Relation:
        f(program.relations);
        return true;
    case DeclarationKind::Event:
        f(program.events);
        return true;
    case DeclarationKind::Condition:
        f(program.conditions);
        return true;
    case DeclarationKind::Class:
        f(program.classes);
        return true;
    case DeclarationKind::Rule:
        f(program.rules);
        return true;
    case DeclarationKind::Instance:
    case DeclarationKind::Sync:
        break; // scoped: above
    }
    return false;
}

// Every plan term: the main plan's (scope "") and each class body (scope: its class).
template<class P, class F>
void forEachTerm(P &program, F &&f) {
    if (program.plan)
        f(program.plan->body, std::string());
    for (auto &cls : program.classes)
        if (cls.body)
            f(*cls.body, cls.name.text);
}

template<class N, class F>
void forEachNode(N &node, F &&f) {
    f(node);
    for (auto &child : node.children)
        forEachNode(child, f);
}

template<class E, class F>
void forEachSubExpr(E &expr, F &&f) {
    f(expr);
    for (auto &arg : expr.args)
        forEachSubExpr(arg, f);
}

// Every expression of the program with the name of the declaration holding it.
template<class P, class F>
void forEachExpr(P &program, F &&f) {
    const auto inEffects = [&f](auto &effects, const std::string &where) {
        for (auto &effect : effects)
            forEachSubExpr(effect.expr, [&](auto &e) { f(e, where); });
    };
    const auto inRules = [&](auto &rules, const std::string &owner) {
        for (auto &rule : rules) {
            const std::string where = "the rule " + rule.name.text + owner;
            forEachSubExpr(rule.when, [&](auto &e) { f(e, where); });
            inEffects(rule.then, where);
        }
    };
    const auto inActions = [&f](auto &actions) {
        for (auto &action : actions)
            for (auto &actual : action.actuals)
                forEachSubExpr(actual.value,
                               [&](auto &e) { f(e, "the action " + action.name.text); });
    };
    for (auto &condition : program.conditions)
        forEachSubExpr(condition.expr,
                       [&](auto &e) { f(e, "the condition " + condition.name.text); });
    for (auto &cls : program.classes) {
        const std::string where = "the class " + cls.name.text;
        for (auto &pre : cls.pre)
            forEachSubExpr(pre, [&](auto &e) { f(e, where); });
        if (cls.primitive)
            for (auto &arg : cls.primitive->args)
                forEachSubExpr(arg.value, [&](auto &e) { f(e, where); });
        inEffects(cls.effects, where);
        inRules(cls.rules, " of the class " + cls.name.text);
        inActions(cls.actions);
    }
    inActions(program.actions);
    inRules(program.rules, "");
    if (program.plan)
        for (auto &param : program.plan->params)
            forEachSubExpr(param.value, [&](auto &e) { f(e, "the plan's parameters"); });
}

// The uses of ref: each name that refers to it, with where it is. Written once for
// finding (const) and renaming (mutable).
template<class P, class F>
void forEachUse(P &program, const DeclarationRef &ref, F &&f) {
    const std::string &name = ref.name;
    switch (ref.kind) {
    case DeclarationKind::Relation:
        forEachExpr(program, [&](auto &expr, const std::string &where) {
            if (expr.kind == lang::ExprKind::Call && expr.text == name)
                f(expr.text, where);
        });
        return;
    case DeclarationKind::Event:
    case DeclarationKind::Condition:
        forEachTerm(program, [&](auto &root, const std::string &scope) {
            const std::string where = scope.empty() ? "the plan" : "the body of " + scope;
            forEachNode(root, [&](auto &node) {
                if (ref.kind == DeclarationKind::Event && node.kind == lang::NodeKind::React
                    && node.name.text == name)
                    f(node.name.text, where);
                if (ref.kind == DeclarationKind::Condition)
                    for (auto &guard : node.guards)
                        if (guard.condition.text == name)
                            f(guard.condition.text, where);
            });
        });
        return;
    case DeclarationKind::Sync:
        forEachTerm(program, [&](auto &root, const std::string &scope) {
            if (scope != ref.scope)
                return;
            const std::string where = scope.empty() ? "the plan" : "the body of " + scope;
            forEachNode(root, [&](auto &node) {
                if (node.kind == lang::NodeKind::Par && node.name.text == name)
                    f(node.name.text, where);
            });
        });
        return;
    case DeclarationKind::Rule:
        return; // nothing names a rule
    case DeclarationKind::Class:
        for (auto &action : program.actions)
            if (action.className.text == name)
                f(action.className.text, "the action " + action.name.text);
        for (auto &cls : program.classes)
            for (auto &action : cls.actions)
                if (action.className.text == name)
                    f(action.className.text,
                      "the action " + action.name.text + " of the class " + cls.name.text);
        return;
    case DeclarationKind::Instance: {
        forEachTerm(program, [&](auto &root, const std::string &scope) {
            if (scope != ref.scope)
                return;
            const std::string where = scope.empty() ? "the plan" : "the body of " + scope;
            forEachNode(root, [&](auto &node) {
                if (node.kind == lang::NodeKind::Act && node.name.text == name)
                    f(node.name.text, where);
            });
        });
        const auto inSyncs = [&](auto &syncs) {
            for (auto &sync : syncs)
                for (auto &rule : sync.rules) {
                    if (rule.first.text == name)
                        f(rule.first.text, "the sync graph " + sync.name.text);
                    if (rule.second.text == name)
                        f(rule.second.text, "the sync graph " + sync.name.text);
                }
        };
        if (ref.scope.empty()) {
            inSyncs(program.syncs);
            const auto inEffects = [&](auto &effects, const std::string &where) {
                for (auto &effect : effects)
                    if (effect.kind == lang::EffectKind::Backup && effect.text == name)
                        f(effect.text, where);
            };
            for (auto &cls : program.classes) {
                inEffects(cls.effects, "the class " + cls.name.text);
                for (auto &rule : cls.rules)
                    inEffects(rule.then, "the rule " + rule.name.text);
            }
            for (auto &rule : program.rules)
                inEffects(rule.then, "the rule " + rule.name.text);
        } else {
            for (auto &cls : program.classes)
                if (cls.name.text == ref.scope)
                    inSyncs(cls.syncs);
        }
        return;
    }
    }
}

} // namespace

bool isDeclaredName(const std::string &name) {
    if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
        return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

std::vector<std::string>
declarationNames(const lang::Program &program, DeclarationKind kind, const std::string &scope) {
    std::vector<std::string> names;
    withList(program, kind, scope, [&names](const auto &list) {
        for (const auto &decl : list)
            names.push_back(decl.name.text);
    });
    return names;
}

std::optional<std::size_t> declarationIndex(const lang::Program &program,
                                            const DeclarationRef &ref) {
    std::optional<std::size_t> index;
    withList(program, ref.kind, ref.scope, [&](const auto &list) {
        for (std::size_t i = 0; i < list.size(); ++i)
            if (list[i].name.text == ref.name) {
                index = i;
                return;
            }
    });
    return index;
}

std::string fragmentName(const lang::Program &fragment, DeclarationKind kind) {
    std::string name;
    withList(fragment, kind, {}, [&name](const auto &list) {
        if (list.size() == 1)
            name = list.front().name.text;
    });
    return name;
}

lang::Program copyDeclaration(const lang::Program &program, const DeclarationRef &ref) {
    return copyDeclarationAt(program, ref.kind, ref.scope, declarationIndex(program, ref).value());
}

lang::Program copyDeclarationAt(const lang::Program &program,
                                DeclarationKind kind,
                                const std::string &scope,
                                std::size_t index) {
    lang::Program fragment;
    withList(program, kind, scope, [&](const auto &from) {
        withList(fragment, kind, {}, [&](auto &to) {
            if constexpr (std::is_same_v<decltype(from[0]), decltype(std::as_const(to)[0])>)
                to.push_back(from[index]);
        });
    });
    return fragment;
}

lang::Program takeDeclaration(lang::Program &program, const DeclarationRef &ref) {
    lang::Program fragment = copyDeclaration(program, ref);
    const std::size_t index = declarationIndex(program, ref).value();
    withList(program, ref.kind, ref.scope, [index](auto &list) {
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(index));
    });
    return fragment;
}

void putDeclaration(lang::Program &program,
                    DeclarationKind kind,
                    const std::string &scope,
                    std::size_t index,
                    lang::Program fragment) {
    withList(fragment, kind, {}, [&](auto &from) {
        withList(program, kind, scope, [&](auto &to) {
            if constexpr (std::is_same_v<decltype(from), decltype(to)>)
                to.insert(to.begin() + static_cast<std::ptrdiff_t>(std::min(index, to.size())),
                          std::move(from.front()));
        });
    });
}

Status canAdd(const lang::Program &program,
              DeclarationKind kind,
              const std::string &scope,
              const std::string &name) {
    if (!isDeclaredName(name))
        return Status::failure("'" + name
                               + "' is no name: a letter or '_', then letters, digits, '_' or "
                                 "'-'");
    if (!withList(program, kind, scope, [](const auto &) {}))
        return Status::failure(kind == DeclarationKind::Instance || kind == DeclarationKind::Sync
                                   ? "'" + scope + "' is no composite class"
                                   : std::string("a ") + declarationKeyword(kind)
                                         + " belongs to the plan, not to a class");
    if (declarationIndex(program, DeclarationRef{kind, scope, name}))
        return Status::failure(std::string("there is already a ") + declarationKeyword(kind)
                               + " named '" + name + "'");
    return succeeded();
}

Status canRemove(const lang::Program &program, const DeclarationRef &ref) {
    if (!declarationIndex(program, ref))
        return Status::failure(std::string("there is no ") + declarationKeyword(ref.kind)
                               + " named '" + ref.name + "'");
    if (const std::optional<std::string> use = firstUse(program, ref))
        return Status::failure("'" + ref.name + "' is used by " + *use);
    return succeeded();
}

Status canRename(const lang::Program &program, const DeclarationRef &ref, const std::string &name) {
    if (!declarationIndex(program, ref))
        return Status::failure(std::string("there is no ") + declarationKeyword(ref.kind)
                               + " named '" + ref.name + "'");
    if (name == ref.name)
        return Status::failure("the name is unchanged");
    if (Status free = canAdd(program, ref.kind, ref.scope, name); !free.ok())
        return free;
    // An undeclared name already written somewhere would be taken over by the rename and
    // renamed back by its undo: refuse rather than lose that difference.
    if (const std::optional<std::string> use =
            firstUse(program, DeclarationRef{ref.kind, ref.scope, name}))
        return Status::failure("'" + name + "' is already written in " + *use);
    return succeeded();
}

std::optional<std::string> firstUse(const lang::Program &program, const DeclarationRef &ref) {
    std::optional<std::string> found;
    forEachUse(program, ref, [&found](const auto &, const std::string &where) {
        if (!found)
            found = where;
    });
    return found;
}

void renameDeclaration(lang::Program &program, const DeclarationRef &ref, const std::string &name) {
    forEachUse(program, ref, [&name](auto &text, const std::string &) { text = name; });
    withList(program, ref.kind, ref.scope, [&](auto &list) {
        for (auto &decl : list)
            if (decl.name.text == ref.name)
                decl.name.text = name;
    });
}

} // namespace yalta::editor::commands
