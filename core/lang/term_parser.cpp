#include "lang/parse_parts.h"

#include <cmath>
#include <initializer_list>

namespace yalta::lang::detail {

namespace {

std::optional<State> stateFromWord(std::string_view word) {
    static const std::pair<std::string_view, State> kWords[] = {
        {"nil", State::Nil},     {"begin", State::Begin}, {"delay", State::Delay},
        {"await", State::Await}, {"armed", State::Armed}, {"exec", State::Exec},
        {"final", State::Final}, {"trap", State::Trap},
    };
    for (const auto &[text, state] : kWords)
        if (text == word)
            return state;
    return std::nullopt;
}

std::string listStates(std::initializer_list<State> allowed) {
    std::string list;
    for (State s : allowed) {
        if (!list.empty())
            list += ", ";
        list += stateName(s);
    }
    return list;
}

bool contains(std::initializer_list<State> allowed, State state) {
    for (State s : allowed)
        if (s == state)
            return true;
    return false;
}

// An optional trailing STATE, as in (act TYPE NAME [STATE]) or (condition C [STATE]).
State optionalState(TokenCursor &cursor,
                    std::string_view construct,
                    std::initializer_list<State> allowed) {
    State initial = *allowed.begin();
    if (cursor.kind() != TokenKind::Symbol)
        return initial;
    std::optional<State> state = stateFromWord(cursor.token().text);
    if (!state || !contains(allowed, *state)) {
        cursor.error(cursor.token().pos, "unknown state " + cursor.describeToken() + " for "
                                             + std::string(construct) + " (expected "
                                             + listStates(allowed) + ")");
        cursor.advance();
        return initial;
    }
    cursor.advance();
    return *state;
}

// `(alt [STATE] NUM ...)` and `(par [STATE] SYNC ...)`: a state word is a state only when
// another atom follows it; otherwise it is the number or the sync name itself.
struct LeadingAtoms {
    State state;
    Token subject;
    bool ok = true;
};

LeadingAtoms readStateAndSubject(TokenCursor &cursor,
                                 std::string_view construct,
                                 std::string_view subjectWhat,
                                 std::initializer_list<State> allowed) {
    LeadingAtoms result{*allowed.begin(), {}, true};
    if (!cursor.atAtom()) {
        cursor.unexpected(subjectWhat);
        result.ok = false;
        return result;
    }
    Token first = cursor.token();
    std::string firstText(first.text);
    first.text = {};
    cursor.advance();
    std::optional<State> asState =
        first.kind == TokenKind::Symbol ? stateFromWord(firstText) : std::nullopt;
    if (asState && cursor.atAtom()) {
        if (!contains(allowed, *asState))
            cursor.error(first.pos, "unknown state '" + firstText + "' for "
                                        + std::string(construct) + " (expected "
                                        + listStates(allowed) + ")");
        else
            result.state = *asState;
        result.subject = cursor.token();
        result.subject.value = std::string(cursor.token().text);
        cursor.advance();
        return result;
    }
    result.subject = first;
    result.subject.value = firstText;
    return result;
}

bool isIdentifierText(const std::string &s) {
    return !s.empty()
           && ((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z') || s[0] == '_');
}

// Reads the rest of the list into node's children, one parse(cursor) each; false if any
// could not be read.
template<class Parse>
bool readChildren(TokenCursor &cursor, Node &node, Parse parse) {
    bool ok = true;
    GatheredNodes children(cursor.nodeChunks(), node.children);
    while (!cursor.atListEnd()) {
        if (std::optional<Node> child = parse(cursor))
            children.push(std::move(*child));
        else
            ok = false;
        if (children.wantsCount())
            children.expect(cursor.listsLeftInList());
    }
    children.settle();
    return ok;
}

void readBranches(TokenCursor &cursor, Node &node) {
    readChildren(cursor, node, parseBranch);
}

void takeTrailing(TokenCursor &cursor, Node &node) {
    if (cursor.kind() == TokenKind::Close)
        if (Comments lines = cursor.takeCommentsBefore(cursor.token().pos); !lines.empty())
            node.comments.editTrailing() = std::move(lines);
}

// (seq Instruction ...)
bool parseSeq(TokenCursor &cursor, Node &node) {
    node.kind = NodeKind::Seq;
    const bool ok = readChildren(cursor, node, parseInstruction);
    if (node.children.empty() && ok)
        cursor.error(node.pos, "empty seq: a seq holds at least one instruction "
                               "(write (seq nothing))");
    return ok || !node.children.empty();
}

// (alt [begin|await] NUM S S ...)
bool parseAlt(TokenCursor &cursor, Node &node) {
    node.kind = NodeKind::Alt;
    LeadingAtoms lead =
        readStateAndSubject(cursor, "alt", "an alternative number", {State::Begin, State::Await});
    if (!lead.ok)
        return false;
    node.state = lead.state;
    node.name.pos = lead.subject.pos;
    if (lead.subject.kind == TokenKind::Number && lead.subject.malformed)
        return false;
    if (lead.subject.kind == TokenKind::Number) {
        double n = lead.subject.number;
        if (n != std::floor(n) || n < 1 || n > 1e9
            || lead.subject.value.find_first_of(".eE") != std::string::npos) {
            cursor.error(lead.subject.pos, "alternative number must be a positive integer or a "
                                           "name, found '"
                                               + lead.subject.value + "'");
            return false;
        }
        node.name.text = std::to_string(static_cast<long long>(n));
    } else if (lead.subject.kind == TokenKind::Symbol && isIdentifierText(lead.subject.value)) {
        node.name.text = lead.subject.value;
    } else {
        cursor.error(lead.subject.pos, "alternative number must be a positive integer or a name, "
                                       "found '"
                                           + lead.subject.value + "'");
        return false;
    }
    readBranches(cursor, node);
    if (node.children.empty()) {
        cursor.unexpected("a branch (seq ...) of alternative " + node.name.text);
        return false;
    }
    return true;
}

// (par [begin|exec|final] SYNC S S ...)
bool parsePar(TokenCursor &cursor, Node &node) {
    node.kind = NodeKind::Par;
    LeadingAtoms lead = readStateAndSubject(cursor, "par", "a sync graph name or 'none'",
                                            {State::Begin, State::Exec, State::Final});
    if (!lead.ok)
        return false;
    node.state = lead.state;
    if (lead.subject.kind != TokenKind::Symbol || !isIdentifierText(lead.subject.value)
        || lead.subject.value.find('.') != std::string::npos) {
        cursor.error(lead.subject.pos,
                     "expected a sync graph name or 'none', found '" + lead.subject.value + "'");
        return false;
    }
    node.name = {lead.subject.value, lead.subject.pos};
    readBranches(cursor, node);
    if (node.children.empty()) {
        cursor.unexpected("a branch (seq ...) of the par");
        return false;
    }
    return true;
}

// (condition NAME [nil|await])
std::optional<Guard> parseGuard(TokenCursor &cursor) {
    Guard guard;
    guard.pos = cursor.token().pos;
    guard.comments = cursor.takeCommentsBefore(guard.pos);
    if (cursor.kind() != TokenKind::Open) {
        cursor.unexpected("(condition NAME)");
        cursor.skipItem();
        return std::nullopt;
    }
    TokenCursor::Frame frame = cursor.enter();
    if (!cursor.isSymbol("condition")) {
        cursor.unexpected("(condition NAME)");
        cursor.skipRest(frame);
        return std::nullopt;
    }
    cursor.advance();
    std::optional<Name> name = cursor.name("a condition name or T");
    if (!name) {
        cursor.skipRest(frame);
        return std::nullopt;
    }
    guard.condition = std::move(*name);
    guard.state = optionalState(cursor, "condition", {State::Nil, State::Await});
    cursor.leave(frame, "of the condition");
    return guard;
}

// (cond (condition C [STATE]) S ...)
bool parseCond(TokenCursor &cursor, Node &node) {
    node.kind = NodeKind::Cond;
    bool ok = true;
    while (!cursor.atListEnd()) {
        std::optional<Guard> guard = parseGuard(cursor);
        if (!guard) {
            ok = false;
            continue;
        }
        if (cursor.atListEnd()) {
            cursor.unexpected("a branch (seq ...) after (condition " + guard->condition.text + ")");
            return false;
        }
        std::optional<Node> branch = parseBranch(cursor);
        if (!branch) {
            ok = false;
            continue;
        }
        node.guards.push_back(std::move(*guard));
        node.children.push_back(std::move(*branch));
    }
    if (node.children.empty()) {
        if (ok)
            cursor.unexpected("(condition NAME) and its branch");
        return false;
    }
    return true;
}

// (tq (condition C [STATE]) S)
bool parseTq(TokenCursor &cursor, Node &node) {
    node.kind = NodeKind::Tq;
    std::optional<Guard> guard = parseGuard(cursor);
    if (!guard)
        return false;
    if (cursor.atListEnd()) {
        cursor.unexpected("the loop body (seq ...)");
        return false;
    }
    std::optional<Node> body = parseBranch(cursor);
    if (!body)
        return false;
    node.guards.push_back(std::move(*guard));
    node.children.push_back(std::move(*body));
    return true;
}

// (act TYPE ACTION [STATE])
bool parseAct(TokenCursor &cursor, Node &node) {
    node.kind = NodeKind::Act;
    if (cursor.kind() != TokenKind::Symbol) {
        cursor.unexpected("an action type (ActAtom, ActCont or ActComp)");
        return false;
    }
    std::string_view type = cursor.token().text;
    if (type == "ActAtom" || type == "Act_Atom")
        node.actType = ActType::Atom;
    else if (type == "ActCont" || type == "Act_Cont")
        node.actType = ActType::Cont;
    else if (type == "ActComp" || type == "Act_Comp")
        node.actType = ActType::Comp;
    else {
        cursor.error(cursor.token().pos, "unknown action type " + cursor.describeToken()
                                             + " (expected ActAtom, ActCont or ActComp)");
        return false;
    }
    cursor.advance();
    std::optional<Name> name = cursor.name("an action name", true);
    if (!name)
        return false;
    node.name = std::move(*name);
    node.state = optionalState(cursor, "act",
                               {State::Nil, State::Delay, State::Await, State::Armed, State::Exec,
                                State::Final, State::Trap});
    return true;
}

// (react EVENT [nil|await])
bool parseReact(TokenCursor &cursor, Node &node) {
    node.kind = NodeKind::React;
    std::optional<Name> event = cursor.name("an event name");
    if (!event)
        return false;
    node.name = std::move(*event);
    node.state = optionalState(cursor, "react", {State::Nil, State::Await});
    return true;
}

} // namespace

std::optional<Node> parseInstruction(TokenCursor &cursor) {
    SourcePos pos = cursor.token().pos;
    if (cursor.isSymbol("nothing")) {
        Node node;
        node.pos = pos;
        if (Comments lines = cursor.takeCommentsBefore(pos); !lines.empty())
            node.comments.editLeading() = std::move(lines);
        node.kind = NodeKind::Nothing;
        cursor.advance();
        return node;
    }
    if (cursor.kind() != TokenKind::Open) {
        cursor.unexpected("an instruction (seq, par, alt, cond, tq, act, react or nothing)");
        cursor.skipItem();
        return std::nullopt;
    }
    Comments comments = cursor.takeCommentsBefore(pos);
    TokenCursor::Frame frame = cursor.enter();
    if (cursor.kind() != TokenKind::Symbol) {
        cursor.unexpected("an instruction keyword");
        cursor.skipRest(frame);
        return std::nullopt;
    }
    // A view of the source, which outlives the parse.
    const std::string_view head = cursor.token().text;
    SourcePos headPos = cursor.token().pos;
    cursor.advance();
    if (!isInstructionKeyword(head)) {
        cursor.error(headPos, "unknown instruction '" + std::string(head)
                                  + "' (expected seq, par, alt, cond, tq, act, react or nothing)");
        cursor.skipRest(frame);
        return std::nullopt;
    }
    return parseInstructionBody(cursor, frame, head, pos, std::move(comments));
}

bool isInstructionKeyword(std::string_view head) {
    return head == "seq" || head == "alt" || head == "par" || head == "cond" || head == "tq"
           || head == "act" || head == "react";
}

std::optional<Node> parseInstructionBody(TokenCursor &cursor,
                                         const TokenCursor::Frame &frame,
                                         std::string_view head,
                                         SourcePos pos,
                                         Comments comments) {
    Node node;
    node.pos = pos;
    if (!comments.empty())
        node.comments.editLeading() = std::move(comments);
    bool ok = false;
    if (head == "seq")
        ok = parseSeq(cursor, node);
    else if (head == "alt")
        ok = parseAlt(cursor, node);
    else if (head == "par")
        ok = parsePar(cursor, node);
    else if (head == "cond")
        ok = parseCond(cursor, node);
    else if (head == "tq")
        ok = parseTq(cursor, node);
    else if (head == "act")
        ok = parseAct(cursor, node);
    else if (head == "react")
        ok = parseReact(cursor, node);
    if (!ok) {
        cursor.skipRest(frame);
        return std::nullopt;
    }
    takeTrailing(cursor, node);
    cursor.leave(frame, "of '" + std::string(head) + "'");
    return node;
}

std::optional<Node> parseBranch(TokenCursor &cursor) {
    std::optional<Node> node = parseInstruction(cursor);
    if (!node || node->kind == NodeKind::Seq)
        return node;
    Node seq = Node::seq();
    seq.pos = node->pos;
    seq.comments = std::move(node->comments);
    node->comments = CommentBox();
    seq.children.push_back(std::move(*node));
    return seq;
}

void flattenSeqs(Node &node) {
    for (Node &child : node.children)
        flattenSeqs(child);
    if (node.kind != NodeKind::Seq)
        return;
    bool nested = false;
    for (const Node &child : node.children)
        nested = nested || child.kind == NodeKind::Seq;
    if (!nested)
        return;
    std::size_t count = 0;
    for (const Node &child : node.children)
        count += child.kind == NodeKind::Seq ? child.children.size() : 1;
    std::vector<Node> flat;
    flat.reserve(count);
    Comments carried; // comments left at the end of a nested seq go to what follows it
    for (Node &child : node.children) {
        if (child.kind != NodeKind::Seq) {
            if (!carried.empty()) {
                Comments &lines = child.comments.editLeading();
                lines.insert(lines.begin(), carried.begin(), carried.end());
                carried.clear();
            }
            flat.push_back(std::move(child));
            continue;
        }
        Comments leading = std::move(carried);
        leading.insert(leading.end(), child.comments.leading().begin(),
                       child.comments.leading().end());
        carried.clear();
        for (std::size_t i = 0; i < child.children.size(); ++i) {
            Node &inner = child.children[i];
            if (i == 0 && !leading.empty()) {
                Comments &lines = inner.comments.editLeading();
                lines.insert(lines.begin(), leading.begin(), leading.end());
            }
            flat.push_back(std::move(inner));
        }
        carried = child.comments.trailing();
    }
    if (!carried.empty()) {
        Comments &lines = node.comments.editTrailing();
        lines.insert(lines.begin(), carried.begin(), carried.end());
    }
    node.children = std::move(flat);
}

} // namespace yalta::lang::detail
