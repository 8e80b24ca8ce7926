#pragma once
// The process's CPU time (user + system, every thread), in seconds: steadier than wall time on a
// shared machine, and what a benchmark of a long loop quotes.
#include <sys/resource.h>

namespace candide {

inline double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace candide
