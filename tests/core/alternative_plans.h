#pragma once

// Plans whose outcome depends on the operator's alternative, with the world they run in:
// for the simulator's tests in the core and the Simulation view's in the studio.

namespace yalta::test {

// An empty world: the plans below declare their own relations.
inline constexpr const char *kEmptyWorld = R"({"objects": {}})";

// Only branch 2 of alternative 1 makes (ready "b"), which use_b needs afterwards.
inline constexpr const char *kOneGoodBranch = R"((yalta 1)
(relation ready 1)
(class make (kind atomic) (params what) (duration 1 2) (effects (add (ready what))))
(class use (kind atomic) (params what) (duration 1 1) (pre (ready what)))
(action make_a make (what "a"))
(action make_b make (what "b"))
(action use_b use (what "b"))
(plan p (params)
  (seq (alt 1 (seq (act ActAtom make_a)) (seq (act ActAtom make_b))) (act ActAtom use_b))))";

// Neither branch makes (ready "c").
inline constexpr const char *kNoGoodBranch = R"((yalta 1)
(relation ready 1)
(class make (kind atomic) (params what) (duration 1 2) (effects (add (ready what))))
(class use (kind atomic) (params what) (duration 1 1) (pre (ready what)))
(action make_a make (what "a"))
(action make_b make (what "b"))
(action use_c use (what "c"))
(plan p (params)
  (seq (alt 1 (seq (act ActAtom make_a)) (seq (act ActAtom make_b))) (act ActAtom use_c))))";

} // namespace yalta::test
