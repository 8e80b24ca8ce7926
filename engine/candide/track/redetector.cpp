#include "candide/track/redetector.h"

#include "candide/geometry/fit.h"
#include "candide/texture/gray_image.h"
#include "candide/track/propagation.h"
#include "candide/track/refined_start.h"
#include "candide/util/stopwatch.h"

namespace candide {

Redetector::Redetector(TrackingModels& models, const LostRule& lost, DetectorChoice choice)
    : models_(models), lost_(lost), choice_(choice), scorer_(models.basis, models.image, models.texture) {}

std::optional<FrameRecord> Redetector::attempt(const cv::Mat& frame, int f, std::string* why) {
  Stopwatch watch;
  const cv::Mat gray = to_gray(frame);
  const auto found = detect_fit(models_.basis, gray, choice_, /*solve_shape=*/false, why);
  if (!found) return std::nullopt;
  FrameRecord rec;
  rec.frame = f;
  rec.source = found->source;
  rec.b = fit_to_parameters(found->fit, models_.basis);
  // The detection is a placement; the texture model refines it (Eq. 4, as for the start).
  const AdaptResult r = refine_placement(scorer_, models_.settings.exhaustive, gray, rec.b);
  rec.b = r.b;
  rec.evaluations = r.evaluations;
  const Eigen::Matrix2Xd vertices = project_parameters(rec.b, models_.basis);
  Eigen::VectorXf x, xhat;
  scorer_.set_frame(gray);
  const bool texture_ok = scorer_.texture(rec.b, x);
  models_.texture.reconstruct(x, xhat);
  rec.error = (x - xhat).squaredNorm();
  lost_.stamp(rec);
  if (auto lost = lost_.why_lost(rec.b, vertices, rec.error, texture_ok, gray.size())) {
    if (why) *why = "the detection's fit is not accepted: " + *lost;
    return std::nullopt;
  }
  rec.status = FrameStatus::redetected;
  rec.ms = watch.ms();
  return rec;
}

}  // namespace candide
