#pragma once

#include <string>

namespace yalta::editor {

// What an edit of a PlanDocument changed, so that a view can tell a change of the plan
// term (and which subtree) from a change of the declarations only.
struct DocumentChange {
    enum class Kind {
        Term,         // the subtree at nodeId changed (nodes added, removed, renamed)
        Declarations, // classes, instances, conditions or sync rules; the term is as it was
        Whole,        // the whole text was replaced (a file loaded, a text applied)
    };
    Kind kind = Kind::Whole;
    std::string nodeId; // Term: the root of the subtree that changed

    // Whether a view of the declarations must look again: anything but an edit of the
    // main plan's term ("CLASS:0.1" is in a class body, which its declaration holds).
    bool mayChangeDeclarations() const {
        return kind != Kind::Term || nodeId.find(':') != std::string::npos;
    }
    bool operator==(const DocumentChange &other) const = default;
};

} // namespace yalta::editor
