#include "candide/adapt/exhaustive_search_scores.h"

#include <algorithm>
#include <cstring>

namespace candide {

namespace {

uint64_t hash_bits(const double* b, size_t n) {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (size_t i = 0; i < n; ++i) {
    uint64_t bits;
    std::memcpy(&bits, b + i, sizeof bits);
    h = (h ^ bits) * 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
  }
  return h;
}

}  // namespace

size_t ScoredPoints::slot_of(const double* b, size_t n) const {
  const size_t mask = slots_.size() - 1;
  for (size_t s = hash_bits(b, n) & mask;; s = (s + 1) & mask) {
    const int32_t k = slots_[s];
    if (k < 0 || std::memcmp(points_.data() + size_t(k) * n, b, n * sizeof(double)) == 0) return s;
  }
}

void ScoredPoints::grow() {
  const size_t n = errors_.empty() ? 0 : points_.size() / errors_.size();
  slots_.assign(std::max<size_t>(64, 2 * slots_.size()), -1);
  for (size_t k = 0; k < errors_.size(); ++k) slots_[slot_of(points_.data() + k * n, n)] = int32_t(k);
}

double ScoredPoints::operator()(const Eigen::VectorXd& b) {
  const size_t n = size_t(b.size());
  if (2 * (errors_.size() + 1) > slots_.size()) grow();
  const size_t s = slot_of(b.data(), n);
  if (slots_[s] >= 0) {
    ++hits_;
    return errors_[size_t(slots_[s])];
  }
  const double e = error_(b);
  slots_[s] = int32_t(errors_.size());
  points_.insert(points_.end(), b.data(), b.data() + n);
  errors_.push_back(e);
  return e;
}

void ScoredPoints::clear() {
  std::fill(slots_.begin(), slots_.end(), -1);
  points_.clear();
  errors_.clear();
  hits_ = 0;
}

}  // namespace candide
