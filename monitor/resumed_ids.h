#pragma once

#include "lang/program.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace yalta::monitor {

// A run resumed from a checkpoint (semantics.md §8) reports its nodes by their original
// ids, the ids of the plan it started from, while the diagram shows the checkpoint's
// residual term, whose nodes have ids of their own. The checkpoint's `(ids ...)` item
// lists, in the residual term's pre-order, each node's original id ("-" for a node the
// residual term added). This maps one to the other; for a plan that is no checkpoint both
// directions are the identity.
class ResumedIds {
public:
    explicit ResumedIds(const lang::Program &program);

    // The shown id of an original id; a node inside a composite body the residual term
    // does not expand keeps its body part ("0.5:0.1" -> "0.3:0.1").
    std::string shown(const std::string &original) const;
    // The original id a shown node reports under; a node the residual term added shows the
    // node it wraps.
    std::string original(const std::string &shown) const;
    // Every shown node an original id's status goes to: its own, and the node that wraps it.
    std::vector<std::string> shownAll(const std::string &original) const;

private:
    static std::string translate(const std::unordered_map<std::string, std::string> &map,
                                 const std::string &id);

    std::unordered_map<std::string, std::string> m_shownOf;
    std::unordered_map<std::string, std::string> m_originalOf;
    std::unordered_map<std::string, std::string> m_wrapperOf; // original -> shown wrapper
};

} // namespace yalta::monitor
