#pragma once

#include <string>

namespace yalta::bench {

// A plan of `actions` atomic action instances, in pars of two branches of five actions,
// every par with its own sync graph of one `before` and one `with` rule: about 55 bytes
// of text per action, so 100,000 actions make some 5.5 MB.
std::string generatePlan(int actions);

// One par of `branches` single-action branches whose sync graph chains them with
// branches - 1 `before` rules.
std::string generateChainedPar(int branches);

// A plan of `actions` atomic actions (a multiple of 50) for the editor's diagram: pars of
// five branches, one after the other; each branch holds a cond of two branches and a
// nested par, ten actions in all.
std::string generateNestedPlan(int actions);

} // namespace yalta::bench
