#include "cli/bench_timing.h"

#include <algorithm>
#include <cmath>

namespace candide::cli {

namespace {

double elapsed_us(const timespec& from, clockid_t id) {
  timespec now{};
  clock_gettime(id, &now);
  return double(now.tv_sec - from.tv_sec) * 1e6 + double(now.tv_nsec - from.tv_nsec) * 1e-3;
}

// Linear interpolation between order statistics of sorted `v` (the usual "type 7" quantile).
double quantile(const std::vector<double>& v, double q) {
  const double pos = q * double(v.size() - 1);
  const size_t lo = size_t(std::floor(pos)), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
}

}  // namespace

CpuClock::CpuClock() {
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0_);
  clock_gettime(CLOCK_MONOTONIC, &wall0_);
}

double CpuClock::cpu_us() const { return elapsed_us(cpu0_, CLOCK_THREAD_CPUTIME_ID); }
double CpuClock::wall_us() const { return elapsed_us(wall0_, CLOCK_MONOTONIC); }

TimeStats summarize(std::vector<double> cpu, std::vector<double> wall) {
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  TimeStats s;
  s.median = quantile(cpu, 0.5);
  s.min = cpu.front();
  s.max = cpu.back();
  s.p25 = quantile(cpu, 0.25);
  s.p75 = quantile(cpu, 0.75);
  std::vector<double> deviation;
  for (double c : cpu) deviation.push_back(std::abs(c - s.median));
  std::sort(deviation.begin(), deviation.end());
  s.mad = quantile(deviation, 0.5);
  s.wall_median = quantile(wall, 0.5);
  return s;
}

}  // namespace candide::cli
