#include "editor/commands/term_move.h"

#include "editor/commands/node_path.h"
#include "editor/commands/term_insertion.h"

#include <charconv>

namespace yalta::editor::commands {

namespace {

bool within(const std::string &id, const std::string &ancestor) {
    return id == ancestor
           || (id.size() > ancestor.size() && id.compare(0, ancestor.size(), ancestor) == 0
               && id[ancestor.size()] == '.');
}

// The target as it reads once child `removed` of seq `seqId` is erased: later siblings,
// and every place inside them, move up by one.
InsertionTarget
afterRemoval(InsertionTarget target, const std::string &seqId, std::size_t removed) {
    if (target.containerId == seqId) {
        if (target.kind == InsertionTarget::Kind::Instruction && target.index > removed)
            --target.index;
        return target;
    }
    if (!within(target.containerId, seqId))
        return target;
    const std::size_t start = seqId.size() + 1;
    const std::size_t end =
        std::min(target.containerId.find('.', start), target.containerId.size());
    std::size_t child = 0;
    std::from_chars(target.containerId.data() + start, target.containerId.data() + end, child);
    if (child > removed)
        target.containerId =
            seqId + '.' + std::to_string(child - 1) + target.containerId.substr(end);
    return target;
}

} // namespace

std::string commonAncestor(const std::string &a, const std::string &b) {
    std::size_t common = 0; // length of the shared prefix that ends on a whole component
    for (std::size_t i = 0;; ++i) {
        const bool endA = i == a.size(), endB = i == b.size();
        if ((endA || a[i] == '.') && (endB || b[i] == '.'))
            common = i;
        if (endA || endB || a[i] != b[i])
            break;
    }
    return a.substr(0, common);
}

Status checkMove(const lang::Node &root, const std::string &nodeId, const InsertionTarget &target) {
    const lang::Node *node = findNode(root, nodeId);
    const std::optional<ChildPlace> place = placeOf(nodeId);
    const lang::Node *seq = place ? findNode(root, place->parentId) : nullptr;
    if (!node || !seq || seq->kind != lang::NodeKind::Seq)
        return Status::failure("only an instruction of a sequence can be moved");
    if (!targetExists(root, target))
        return Status::failure("there is no such place in the plan");
    if (within(target.containerId, nodeId))
        return Status::failure("a node cannot be moved into itself");
    const bool sameSeq = target.containerId == place->parentId;
    if (sameSeq
        && (target.kind == InsertionTarget::Kind::Body
            || (target.kind == InsertionTarget::Kind::Instruction
                && (target.index == place->index || target.index == place->index + 1))))
        return Status::failure("the node is already there");
    return succeeded();
}

std::string applyMove(lang::Node &root,
                      const std::string &nodeId,
                      const InsertionTarget &target,
                      const std::optional<lang::Guard> &guard) {
    const ChildPlace place = *placeOf(nodeId);
    lang::Node &seq = *findNode(root, place.parentId);
    const auto at = seq.children.begin() + static_cast<std::ptrdiff_t>(place.index);
    lang::Node moved = std::move(*at);
    InsertionTarget where = target;
    if (seq.children.size() == 1) {
        *at = lang::Node{}; // a seq is never empty: the place keeps `nothing`
    } else {
        seq.children.erase(at);
        where = afterRemoval(target, place.parentId, place.index);
    }
    std::vector<lang::Node> instructions;
    instructions.push_back(std::move(moved));
    insertAt(root, where, std::move(instructions), guard);
    switch (where.kind) {
    case InsertionTarget::Kind::Instruction:
        return where.containerId + '.' + std::to_string(where.index);
    case InsertionTarget::Kind::Body:
        return where.containerId + ".0";
    case InsertionTarget::Kind::Branch:
        break;
    }
    return where.containerId + '.' + std::to_string(where.index) + ".0";
}

} // namespace yalta::editor::commands
