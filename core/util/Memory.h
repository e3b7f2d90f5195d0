#pragma once
// The process's heap, seen from the system.

namespace sw {

// Hands the heap memory that was freed back to the system. glibc keeps part of what a stage
// freed resident (in the arenas of the worker threads, or between blocks still in use), so a
// pipeline that runs a memory-hungry stage after another calls this between them. A no-op where
// the C library has no such call.
void returnFreedMemory();

}  // namespace sw
