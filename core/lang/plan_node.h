#pragma once

#include "lang/source_pos.h"

#include <memory>
#include <string>
#include <vector>

namespace yalta::lang {

enum class NodeKind { Seq, Alt, Par, Cond, Act, React, Tq, Nothing };

// Every state of the grammar (Appendix A) plus `armed` (language.md §3). Which states a
// node may carry depends on its kind; Nil and Begin are the initial ones.
enum class State { Nil, Begin, Delay, Await, Armed, Exec, Final, Trap };

enum class ActType { Atom, Cont, Comp };

// `(condition NAME [STATE])` guarding a cond branch or a tq body; NAME `T` is otherwise.
struct Guard {
    Name condition;
    State state = State::Nil;
    SourcePos pos;
    Comments comments;

    bool isOtherwise() const { return condition.text == "T"; }
    bool operator==(const Guard &other) const = default;
};

// The comments of a plan-term node: those above it and those before its closing
// parenthesis. Most nodes have none, so they are kept out of line and allocated only
// when there are some (a plan of 100,000 actions saves 5 MB); copies are deep, equality
// compares contents.
class CommentBox {
public:
    CommentBox() = default;
    CommentBox(const CommentBox &other);
    CommentBox &operator=(const CommentBox &other);
    CommentBox(CommentBox &&) noexcept = default;
    CommentBox &operator=(CommentBox &&) noexcept = default;

    const Comments &leading() const { return m_box ? m_box->leading : kNone; }
    const Comments &trailing() const { return m_box ? m_box->trailing : kNone; }
    Comments &editLeading() { return box().leading; }
    Comments &editTrailing() { return box().trailing; }

    bool operator==(const CommentBox &other) const;

private:
    struct Lines {
        Comments leading;
        Comments trailing;
    };
    Lines &box();

    static const Comments kNone;
    std::unique_ptr<Lines> m_box;
};

// A node of the plan term (language.md §3). One struct for every construct, so that
// passes over the term (ids, printing, layout, interpretation) walk a single shape:
//   Seq:     children = instructions
//   Par:     name = sync graph (or "none"), children = branches (each a Seq)
//   Alt:     name = alternative number, children = branches (each a Seq)
//   Cond:    guards[i] guards children[i] (each a Seq)
//   Tq:      guards[0] is the loop condition, children[0] the body (a Seq)
//   Act:     actType, name = action instance
//   React:   name = event
//   Nothing: no payload
// `id` is the stable id of semantics.md §7 ("0", "0.1", "0.1.0", ...).
struct Node {
    NodeKind kind = NodeKind::Nothing;
    SourcePos pos;
    std::string id;
    State state = State::Nil;
    ActType actType = ActType::Atom;
    Name name;
    std::vector<Guard> guards;
    std::vector<Node> children;
    CommentBox comments;

    static Node seq(std::vector<Node> instructions = {});
    bool operator==(const Node &other) const = default;
};

const char *stateName(State state);
const char *nodeKeyword(NodeKind kind);
const char *actTypeName(ActType type);
// The state a node of this kind starts in: Begin for par and alt, Nil for the others.
State initialState(NodeKind kind);

// Gives every node below root its path id: the i-th sub-term of node n is "n.i".
void assignIds(Node &root, const std::string &rootId = "0");

} // namespace yalta::lang
