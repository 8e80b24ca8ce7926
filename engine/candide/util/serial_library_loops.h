#pragma once
// OpenCV runs its loops (Lucas–Kanade over the tracked points, pyramids, corners, the grey
// conversion of every frame) on a TBB pool of its own. On a face's region these are fractions
// of a millisecond, and the pool's worker then spins between them: measured on the sample
// videos, the decoupled track spent 7–11 % of its CPU on it, with the same tracks and the same
// wall time on one thread (tests/bench/RESULTS.md, "OpenCV's thread pool"). Our own
// parallelism is coarser and already in place — the decode-ahead thread, the GUI's worker,
// `track --jobs` — so the programs ask OpenCV to run its loops on the calling thread. Called
// once at start-up by the programs, not by the engine: a program that links the engine keeps
// OpenCV's pool unless it asks the same.
namespace candide {

void run_library_loops_serially();

}  // namespace candide
