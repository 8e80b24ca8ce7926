#pragma once
// The frames a track learns from: the accepted fit it starts from and the person's key
// frames nearest to it. From them the template or texture model is trained when none was
// trained beforehand (the paper's starting point for a new sequence), and the lost rule
// learns its threshold (track/lost_rule.h). `candide track` and the GUI gather them the
// same way, so the same frames give the same fits and the same lost decisions.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/track/frame_source.h"

namespace candide {

// Enough to span a face's look over a shot without making the first frame slow to start.
constexpr int kMaxAcceptedFrames = 8;

struct AcceptedFrames {
  std::vector<int> frames;            // frame numbers, the start first
  std::vector<cv::Mat> gray;          // 8-bit grey, one per frame
  std::vector<Eigen::VectorXd> b;     // their fits
};

// The start frame `from` (grey `start_gray`) with its fit `start_b`, then the fitted key
// frames of `key_frames` nearest to it (the earlier of two equally near first), read from
// `source`, `max_frames` in all. A key frame that cannot be decoded is left out.
AcceptedFrames gather_accepted_frames(FrameSource& source, int from, const cv::Mat& start_gray, const Eigen::VectorXd& start_b,
                                      const std::vector<FrameRecord>& key_frames,
                                      int max_frames = kMaxAcceptedFrames);

}  // namespace candide
