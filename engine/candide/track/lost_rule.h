#pragma once
// When is a track lost? Not by a magic constant: the threshold comes from the frames a person
// accepted. Each accepted fit is displaced by a full translation search window (Δ = 13 px,
// the §5.1 setting) in the four image directions and scored with Eq. 4; a fit that scores
// worse than the least of those clearly-wrong fits is no better than a fit off by a window,
// and the frame is lost. Besides the error: a fit that is not a number, has a scale ≤ 0,
// leaves the image, or samples a flat texture (a black frame) is lost too.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "candide/core/frame_record.h"
#include "candide/texture/texture_error.h"

namespace candide {

class LostRule {
 public:
  LostRule() = default;
  // `scorer` must use Eq. 4 and the sequence's texture model.
  static LostRule from_accepted(TextureError& scorer, const std::vector<cv::Mat>& gray_frames,
                                const std::vector<Eigen::VectorXd>& fits, double displacement_px = 13.0);

  double threshold() const { return threshold_; }
  void set_threshold(double t) { threshold_ = t; }
  // Records the threshold a fit was judged by in `rec` (FrameRecord::lost_threshold), NaN
  // when there is none (no accepted frame gave one).
  void stamp(FrameRecord& rec) const;

  // Why the fit b on a frame of `size`, with Eq. 4 error `error` and texture validity
  // `texture_ok`, is lost; nullopt when it is not.
  std::optional<std::string> why_lost(const Eigen::VectorXd& b, const Eigen::Matrix2Xd& points, double error,
                                      bool texture_ok, cv::Size size) const;

 private:
  double threshold_ = std::numeric_limits<double>::infinity();
};

}  // namespace candide
