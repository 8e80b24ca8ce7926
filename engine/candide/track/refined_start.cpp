#include "candide/track/refined_start.h"

namespace candide {

AdaptResult refine_placement(TextureError& error, ExhaustiveSettings settings, const cv::Mat& gray,
                             const Eigen::VectorXd& b) {
  settings.error = ErrorKind::pca;
  ExhaustiveSearch search(error, settings);
  AdaptInput in;
  in.gray = &gray;
  in.start = b;
  return search.adapt(in);
}

AdaptResult refine_start(const TrackingModels& models, const cv::Mat& gray, const Eigen::VectorXd& b) {
  TextureError error(models.basis, models.image, models.texture);
  return refine_placement(error, models.settings.exhaustive, gray, b);
}

}  // namespace candide
