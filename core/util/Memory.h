#pragma once
// The process's heap, seen from the system.

namespace sw {

// Hands the heap memory that was freed back to the system. glibc keeps what the worker threads
// of a parallel stage freed in their own arenas, so that a stage's scratch memory stays in the
// resident set, unused, until the process ends; a pipeline that runs a memory-hungry stage after
// another calls this between them. A no-op where the C library has no such call.
void returnFreedMemory();

}  // namespace sw
