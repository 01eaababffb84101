#pragma once

#include "util/large_stack.h"

#include <optional>
#include <utility>

namespace yalta::editor {

// The reader, parser, checker and printer recurse once per level of list nesting, and a
// file may nest 10,000 levels (language.md §5) or try to nest far more, to be refused:
// deeper than the GUI thread's 8 MiB stack allows. The studio runs every such reading of
// a text or file on a 512 MiB reserved stack (util/large_stack.h), as the CLI runs all its
// work, and gets the same diagnostics. `work` runs on another thread while the caller
// waits: it must be plain core work (no QObject made, no signal emitted). Returns its
// result.
template<class Work>
auto onLargeStack(Work &&work) -> decltype(work()) {
    std::optional<decltype(work())> result;
    runWithLargeStack([&] {
        result.emplace(work());
        return 0;
    });
    return std::move(*result);
}

} // namespace yalta::editor
