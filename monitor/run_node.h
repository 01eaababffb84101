#pragma once

#include "lang/program.h"

#include <string>

namespace yalta::monitor {

// A node of the running plan named by its run-time id (semantics.md §7): "0.1" in the
// main plan, "0.1:0.2" in the body of the composite act node 0.1, and so on for deeper
// composites; "NAME/0.0:0.2" in the body of the backup plan NAME. `owner` is the composite class
// whose body holds it (null: the main plan); `localId` its id inside that body.
struct RunNode {
    const lang::Node *node = nullptr;
    const lang::ClassDecl *owner = nullptr;
    std::string localId;
};

// Finds the node of a run-time id; a null node when the plan has none.
RunNode findRunNode(const lang::Program &program, const std::string &runId);
// The composite class a backup plan runs, for its act's id "NAME/0.0" (control.md §2);
// null for any other id.
const lang::ClassDecl *backupClassOf(const lang::Program &program, const std::string &runId);
// The composite class a node runs, when it is an ActComp; null otherwise.
const lang::ClassDecl *compositeClassOf(const lang::Program &program, const RunNode &node);

} // namespace yalta::monitor
