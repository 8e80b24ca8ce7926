#pragma once
// The checks a track runs on each adapted frame beyond the lost rule (track/lost_rule.h),
// because a texture error can stay under its threshold while the fit runs away: an AAM whose
// yaw goes from 30° to 54° in a few frames, its mesh folded onto half the face, still
// samples a face-like texture.
//  - A pose-change bound: no head turns more than kMaxRotationStep degrees between two
//    frames (25 frames a second; the fast synthetic profile is 5° a frame at most), nor
//    changes its size by more than kMaxScaleStep.
//  - The landmarks' opinion: every `review_every` frames, and at once after a suspicious
//    step (over a third of those bounds), the review check (track/review_check.h) writes its
//    distance into the record; beyond kReviewLost the frame is lost.
#include "candide/track/propagation.h"

namespace candide {

inline constexpr double kMaxRotationStep = 12.0;  // degrees per frame
inline constexpr double kMaxScaleStep = 0.2;      // relative change per frame

struct FrameCheckSettings {
  int review_every = 25;      // 0: no periodic review check
  bool landmarks = true;      // false: no detector (the model file is missing); bounds only
};

// Counts what the check did, for the track's report.
struct FrameCheckCounts {
  int reviewed = 0;
  double review_ms = 0;  // time spent in the detector
};

// The combined check. `counts` must outlive it (it may be null).
FrameCheck make_frame_check(const FrameCheckSettings& settings, FrameCheckCounts* counts);

}  // namespace candide
