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
#include <cstdint>
#include <vector>

#include "candide/texture/texture_error.h"

namespace candide {

class ScoredPoints {
 public:
  explicit ScoredPoints(TextureError& error) : error_(error) {}

  // e(b), evaluated (and counted by the error function) only the first time b is seen.
  double operator()(const Eigen::VectorXd& b);
  // A new frame (or reference): every score is stale.
  void clear();
  // Points answered from the scores since the last clear(), without an evaluation.
  long hits() const { return hits_; }

 private:
  TextureError& error_;
  // The points seen, one after the other (their doubles), and their errors; an open-addressing
  // table of their indices (−1: empty) by the hash of b's bits, kept at most half full. A
  // frame's few hundred points then cost no allocation once the first frames have sized them.
  std::vector<double> points_, errors_;
  std::vector<int32_t> slots_;
  long hits_ = 0;
  void grow();
  size_t slot_of(const double* b, size_t n) const;  // b's slot, or the empty one where it goes
};

}  // namespace candide
