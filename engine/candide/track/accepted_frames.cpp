#include "candide/track/accepted_frames.h"

#include <algorithm>
#include <cstdlib>

#include "candide/texture/gray_image.h"

namespace candide {

AcceptedFrames gather_accepted_frames(FrameSource& source, int from, const cv::Mat& start_gray, const Eigen::VectorXd& start_b,
                                      const std::vector<FrameRecord>& key_frames, int max_frames) {
  AcceptedFrames out;
  cv::Mat bgr;
  out.frames.push_back(from);
  out.gray.push_back(start_gray);
  out.b.push_back(start_b);
  std::vector<const FrameRecord*> keys;
  for (const FrameRecord& r : key_frames)
    if (r.status == FrameStatus::key && r.b.size() > 0 && r.frame != from) keys.push_back(&r);
  std::stable_sort(keys.begin(), keys.end(), [from](const FrameRecord* a, const FrameRecord* b) {
    const int da = std::abs(a->frame - from), db = std::abs(b->frame - from);
    return da != db ? da < db : a->frame < b->frame;
  });
  for (const FrameRecord* k : keys) {
    if (static_cast<int>(out.frames.size()) >= max_frames) break;
    if (!source.read(k->frame, bgr)) continue;
    out.frames.push_back(k->frame);
    out.gray.push_back(to_gray(bgr));
    out.b.push_back(k->b);
  }
  return out;
}

}  // namespace candide
