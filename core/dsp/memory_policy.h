#pragma once
// How a long-running interactive process (the GUI) gives memory back.

namespace rb::dsp {

// Returns the free pages of every malloc heap to the system (glibc's malloc_trim). After a big
// job (opening or re-analysing a 15-min 1 kHz session) its freed buffers, JSON texts and SQLite
// values otherwise stay resident in the heaps of the pool threads that freed them: re-analysing
// such a session peaked at 190-240 MB instead of ~150 MB (bench/README.md, "Target 4,
// re-analysis memory"). Unlike a low fixed mmap threshold it leaves the heaps' reuse alone, so
// the live PSD's buffers are not faulted in afresh on every refresh. Call after such a job.
void releaseFreedMemory();

}  // namespace rb::dsp
