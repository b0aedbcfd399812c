#pragma once
// How a long-running interactive process (the GUI) uses malloc.

namespace rb::dsp {

// Blocks of 1 MB and more are mapped for themselves and returned to the system when freed.
// glibc's default raises that threshold to the largest block freed so far (up to 32 MB), after
// which an analysis's buffers, JSON texts and SQLite values stay in the heaps of the threads that
// freed them: re-analysing a 15-min 1 kHz session in the GUI then peaked at 190-240 MB of
// resident memory instead of ~140 MB (bench/README.md, "Target 4, re-analysis memory").
// rollbench-cli does the opposite on purpose, at its start: a short run keeps its buffers to avoid
// faulting them in again. Call once, at the start of main().
void returnLargeBlocksToSystem();

}  // namespace rb::dsp
