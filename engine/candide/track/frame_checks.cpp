#include "candide/track/frame_checks.h"

#include <cmath>
#include <cstdio>

#include "candide/track/review_check.h"
#include "candide/util/stopwatch.h"

namespace candide {

FrameCheck make_frame_check(const FrameCheckSettings& settings, FrameCheckCounts* counts) {
  return [settings, counts](const cv::Mat& gray, FrameRecord& rec, const Eigen::Matrix2Xd& vertices,
                            const FrameRecord& previous) -> std::optional<std::string> {
    double rotation_step = 0, scale_step = 0;
    if (previous.b.size() >= 6) {
      for (int k = 0; k < 3; ++k) rotation_step = std::max(rotation_step, std::abs(rec.b[k] - previous.b[k]));
      scale_step = std::abs(rec.b[5] / previous.b[5] - 1.0);
    }
    char what[128];
    if (rotation_step > kMaxRotationStep || scale_step > kMaxScaleStep) {
      std::snprintf(what, sizeof what, "the pose jumped (%.1f° and %.0f %% of the scale in one frame)", rotation_step,
                    100 * scale_step);
      return std::string(what);
    }
    if (!settings.landmarks) return std::nullopt;
    const bool periodic = settings.review_every > 0 && rec.frame % settings.review_every == 0;
    const bool suspicious = rotation_step > kMaxRotationStep / 3 || scale_step > kMaxScaleStep / 3;
    if (!periodic && !suspicious) return std::nullopt;
    Stopwatch watch;
    const std::optional<double> d = review_frame(gray, vertices);
    if (counts) {
      ++counts->reviewed;
      counts->review_ms += watch.ms();
    }
    if (!d) return std::nullopt;  // no second opinion (a turned face the HOG detector misses)
    rec.review = *d;
    if (*d > kReviewLost) {
      std::snprintf(what, sizeof what,
                    "the landmark detector puts the face elsewhere (%.2f outer-eye-corner distances off)", *d);
      return std::string(what);
    }
    return std::nullopt;
  };
}

}  // namespace candide
