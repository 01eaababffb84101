#pragma once

namespace yalta {

// The programs' allocator policy, set once at the start of main: what a program frees is
// kept for what it allocates next, rather than handed back to the kernel and faulted in
// again. A plan's run, an edit of a large plan in the studio, a parse: each frees large
// buffers (a parser's lists, a run's tables) just before the next needs as much, and
// every fresh page costs a fault, several microseconds on a virtual machine. glibc
// otherwise maps each block over 128 KiB anew and raises that bound only as it sees such
// blocks freed, so the cost depended on what the process happened to free first.
// Nothing where the C library is not glibc.
void keepFreedMemoryForReuse();

} // namespace yalta
