#pragma once

#include "util/result.h"

#include <cstddef>
#include <string>

namespace yalta {

// The largest file the tools read (language.md §5): larger ones are refused, not loaded.
inline constexpr std::size_t kMaxSourceBytes = std::size_t{64} * 1024 * 1024;

// Reads a whole file; refuses one over maxBytes without reading it.
Result<std::string> readFile(const std::string &path, std::size_t maxBytes = kMaxSourceBytes);

// Replaces path's contents atomically: the text goes to a temporary file in the same
// folder, is flushed to disk, then renamed over path. On failure path is untouched.
Status writeFileAtomically(const std::string &path, const std::string &text);

} // namespace yalta
