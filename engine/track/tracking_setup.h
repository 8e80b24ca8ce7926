#pragma once
// What one track runs with once its models are ready (DESIGN §8), made in one place so that
// `candide track` and `candide eval` judge a track alike: an Eq. 4 scorer (each frame's
// error, x̂ for Eq. 7, and the lost rule's test), a second error object for the adapter (its
// kind and Eq. 7 reference change frame by frame, which must not disturb the scorer), the
// adapter of the models' method, and the lost rule learnt from the accepted start fit.
#include <memory>

#include "core/frame_record.h"
#include "track/lost_rule.h"
#include "track/propagation.h"
#include "track/tracking_models.h"

namespace candide {

class TrackingSetup {
 public:
  // `models` must hold the sequence's texture model (trained or loaded) and σ, and outlive
  // this; the adapter is models.settings.method's. `start_gray` is the start frame in grey,
  // `start_b` its accepted fit: the lost threshold is learnt from them.
  TrackingSetup(TrackingModels& models, const cv::Mat& start_gray, const Eigen::VectorXd& start_b);
  // The adapter and the context refer to the members: the object stays where it was made.
  TrackingSetup(const TrackingSetup&) = delete;
  TrackingSetup& operator=(const TrackingSetup&) = delete;

  // Fills the start frame's record with its fit, projected vertices and Eq. 4 error; its
  // status, source and evaluations are the caller's to set.
  void record_start(FrameRecord& first);

  // The context `propagate` runs in, reading frames from `source`.
  PropagationContext context(FrameSource& source) { return {source, *adapter, scorer, lost}; }

  TextureError scorer;         // Eq. 4, the error written for every frame
  TextureError adapter_error;  // what the adapter minimises (Eq. 4 or Eq. 7)
  std::unique_ptr<Adapter> adapter;
  LostRule lost;

 private:
  const ShapeBasis& basis_;
  cv::Mat start_gray_;
  Eigen::VectorXd start_b_;
};

}  // namespace candide
