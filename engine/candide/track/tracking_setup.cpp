#include "candide/track/tracking_setup.h"

#include "candide/geometry/fit.h"

namespace candide {

void train_if_untrained(TrackingModels& models, const AcceptedFrames& accepted) {
  if (!models.trained()) models.train(accepted.gray, accepted.b, kMaxAcceptedFrames);
}

TrackingSetup::TrackingSetup(TrackingModels& models, const AcceptedFrames& accepted)
    : scorer(models.basis, models.image, models.texture),
      adapter_error(models.basis, models.image, models.texture),
      adapter(models.make_adapter(adapter_error)),
      lost(LostRule::from_accepted(scorer, accepted.gray, accepted.b)),
      start_gray_(accepted.gray.at(0)),
      start_b_(accepted.b.at(0)) {}

TrackingSetup::TrackingSetup(TrackingModels& models, const cv::Mat& start_gray, const Eigen::VectorXd& start_b)
    : TrackingSetup(models, AcceptedFrames{{0}, {start_gray}, {start_b}}) {}

void TrackingSetup::record_start(FrameRecord& first) {
  first.b = start_b_;
  Eigen::VectorXf r;
  scorer.set_frame(start_gray_);
  first.error = scorer.residual(start_b_, r);
  lost.stamp(first);
}

std::optional<FrameRecord> TrackingSetup::adapt_one(int frame, const cv::Mat& gray, const cv::Mat& start_gray,
                                                    const Eigen::VectorXd& start_b, const CancelToken* cancel) {
  Eigen::VectorXf x, xhat;
  scorer.set_frame(start_gray);
  scorer.texture(start_b, x);
  scorer.model().reconstruct(x, xhat);
  FrameRecord rec;
  const FrameAdaptation a = adapt_frame(*adapter, scorer, frame, gray, start_gray, start_b, xhat, rec, cancel);
  if (a.cancelled) return std::nullopt;
  lost.stamp(rec);
  rec.status = FrameStatus::adapted;
  return rec;
}

}  // namespace candide
