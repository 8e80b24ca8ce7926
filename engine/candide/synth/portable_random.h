#pragma once
// Random numbers that are the same on every machine, for sequences that must be remade
// exactly from a seed. std::uniform_real_distribution and std::normal_distribution may differ
// between standard libraries; the 53 top bits of mt19937_64 do not, and the rest is done by hand.
#include <cmath>
#include <cstdint>
#include <random>

namespace candide {

class PortableRandom {
 public:
  explicit PortableRandom(uint64_t seed) : engine_(seed) {}
  // Uniform in [lo, hi).
  double operator()(double lo, double hi) {
    const double unit = static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * unit;
  }
  // Standard normal, by the Box–Muller transform of two uniforms (the first kept away from 0).
  double normal() {
    const double u = 1.0 - (*this)(0, 1), v = (*this)(0, 1);
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace candide
