#pragma once
// The small timing harness of `candide bench` (the app does not link Google Benchmark).
// An operation is run in repetitions of enough iterations to last a minimum time; each
// repetition gives one time per operation, and the statistics are taken over repetitions.
// Time is the thread's CPU time: on a shared, loaded machine wall time mostly measures the
// other users, while CPU time is what one core spends on our work. Wall time is kept too.
#include <ctime>
#include <vector>

namespace candide::cli {

// CPU time of the calling thread and wall time, in microseconds since construction.
class CpuClock {
 public:
  CpuClock();
  double cpu_us() const;
  double wall_us() const;

 private:
  timespec cpu0_{}, wall0_{};
};

// Median, spread and extremes of a set of samples (microseconds per operation).
struct TimeStats {
  double median = 0, min = 0, max = 0, p25 = 0, p75 = 0;
  double mad = 0;          // median absolute deviation from the median
  double wall_median = 0;  // the same operation's wall time, median over repetitions
};
// `cpu` and `wall` hold one value per repetition; both non-empty and of the same size.
TimeStats summarize(std::vector<double> cpu, std::vector<double> wall);

struct TimingPlan {
  int repetitions = 10;
  double min_repetition_us = 20000;  // each repetition lasts at least this long (CPU)
  int granularity = 1;               // iterations come in multiples of this (e.g. a sweep of frames)
};

struct Measurement {
  TimeStats stats;
  long iterations_per_repetition = 0;
  int repetitions = 0;
};

// Runs `op(i)` (i counts iterations from 0, so a case can cycle through its frames): one
// warm-up iteration per granule, then the timed repetitions.
template <typename Op>
Measurement measure(Op&& op, const TimingPlan& plan) {
  long i = 0;
  const CpuClock warm;
  for (int k = 0; k < plan.granularity; ++k) op(i++);
  const double per_op = warm.cpu_us() / plan.granularity;
  long iterations = plan.granularity;
  while (iterations * per_op < plan.min_repetition_us) iterations += plan.granularity;
  std::vector<double> cpu, wall;
  for (int r = 0; r < plan.repetitions; ++r) {
    i = 0;
    const CpuClock clock;
    for (long k = 0; k < iterations; ++k) op(i++);
    cpu.push_back(clock.cpu_us() / double(iterations));
    wall.push_back(clock.wall_us() / double(iterations));
  }
  return {summarize(cpu, wall), iterations, plan.repetitions};
}

}  // namespace candide::cli
