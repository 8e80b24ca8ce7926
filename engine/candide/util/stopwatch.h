#pragma once
// Wall time since construction, in milliseconds: what every adapter reports per frame.
#include <chrono>

namespace candide {

class Stopwatch {
 public:
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace candide
