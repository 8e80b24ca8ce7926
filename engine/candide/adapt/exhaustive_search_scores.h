#pragma once
// The errors one frame's exhaustive search has already computed, by the exact point b.
//
// The search scores some points more than once: every step of the exploration's first
// stage sweeps its centre, b itself, once per parameter (dim(b) warps of the same b), and a
// fine level's last sweep, which moves nothing, repeats the one before it for every
// parameter after the last that moved. Within a frame e(b) depends on b alone (the frame
// and the reference stay fixed for the whole search), so a point seen before returns the
// error it had without a warp. The key is b's bits: a hit is the same b exactly and gives
// the value a new evaluation would, so the search's path and result do not change.
#include <Eigen/Core>
#include <string>
#include <unordered_map>

#include "candide/texture/texture_error.h"

namespace candide {

class ScoredPoints {
 public:
  explicit ScoredPoints(TextureError& error) : error_(error) {}

  // e(b), evaluated (and counted by the error function) only the first time b is seen.
  double operator()(const Eigen::VectorXd& b) {
    key_.assign(reinterpret_cast<const char*>(b.data()), sizeof(double) * size_t(b.size()));
    const auto seen = scores_.find(key_);
    if (seen != scores_.end()) {
      ++hits_;
      return seen->second;
    }
    const double e = error_(b);
    scores_.emplace(key_, e);
    return e;
  }
  // A new frame (or reference): every score is stale.
  void clear() {
    scores_.clear();
    hits_ = 0;
  }
  // Points answered from the scores since the last clear(), without an evaluation.
  long hits() const { return hits_; }

 private:
  TextureError& error_;
  std::unordered_map<std::string, double> scores_;
  std::string key_;  // scratch
  long hits_ = 0;
};

}  // namespace candide
