#include "track/tracking_setup.h"

#include "geometry/fit.h"

namespace candide {

TrackingSetup::TrackingSetup(TrackingModels& models, const cv::Mat& start_gray, const Eigen::VectorXd& start_b)
    : scorer(models.basis, models.image, models.texture),
      adapter_error(models.basis, models.image, models.texture),
      adapter(models.make_adapter(adapter_error)),
      lost(LostRule::from_accepted(scorer, {start_gray}, {start_b})),
      basis_(models.basis),
      start_gray_(start_gray),
      start_b_(start_b) {}

void TrackingSetup::record_start(FrameRecord& first) {
  first.b = start_b_;
  first.landmarks = project_parameters(start_b_, basis_);
  Eigen::VectorXf r;
  scorer.set_frame(start_gray_);
  first.error = scorer.residual(start_b_, r);
}

}  // namespace candide
