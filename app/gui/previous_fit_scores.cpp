#include "gui/previous_fit_scores.h"

#include <limits>

#include "candide/texture/gray_image.h"
#include "candide/texture/texture_error.h"

namespace candide::gui {

std::vector<PreviousFitScore> score_previous_fits(const TrackingModels& models, FrameSource& source,
                                                  const std::vector<FrameRecord>& previous, const CancelToken& cancel,
                                                  const std::function<void(int)>& progress) {
  TextureError scorer(models.basis, models.image, models.texture);
  std::vector<PreviousFitScore> out;
  out.reserve(previous.size());
  Eigen::VectorXf residual;
  cv::Mat bgr, gray;
  for (const FrameRecord& r : previous) {
    if (cancel.requested()) break;
    double error = std::numeric_limits<double>::quiet_NaN();
    if (source.read(r.frame, bgr) && !bgr.empty()) {
      gray = to_gray(bgr);
      scorer.set_frame(gray);
      error = scorer.residual(r.b, residual);  // Eq. 4, as propagation scores its own fits
    }
    out.push_back({r.frame, error});
    if (progress) progress(static_cast<int>(out.size()));
  }
  return out;
}

}  // namespace candide::gui
