#pragma once
// The scene the Google Benchmark programs time on: the same real scene as `candide bench`
// (app/bench/benchmark_scene.h: the real model, franck.mp4 frames 0–24, their tracked
// fits and the models trained on them), built once per process.
#include "bench/benchmark_scene.h"

namespace candide::bench {

const BenchmarkScene& scene();

}  // namespace candide::bench
