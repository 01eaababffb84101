#pragma once

#include <cstddef>
#include <functional>

namespace yalta {

// The reader, parser, checker and printer recurse once per level of list nesting, and a
// file may nest 10,000 levels (language.md §5). Programs that take arbitrary files run
// that work on a thread with a large stack (reserved address space; only the pages
// touched are used). Returns work's result; runs it on the calling thread if no thread
// can be made.
int runWithLargeStack(const std::function<int()> &work, std::size_t bytes = std::size_t{1} << 29);

} // namespace yalta
