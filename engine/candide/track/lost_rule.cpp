#include "candide/track/lost_rule.h"

#include <algorithm>
#include <cmath>

#include "candide/util/input_error.h"

namespace candide {

LostRule LostRule::from_accepted(TextureError& scorer, const std::vector<cv::Mat>& gray_frames,
                                 const std::vector<Eigen::VectorXd>& fits, double displacement_px) {
  if (gray_frames.empty() || gray_frames.size() != fits.size())
    throw InputError("The lost-track rule needs at least one accepted frame with its fit.");
  LostRule rule;
  Eigen::VectorXf r;
  for (size_t f = 0; f < fits.size(); ++f) {
    scorer.set_frame(gray_frames[f]);
    const double dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : dirs) {
      Eigen::VectorXd b = fits[f];
      b[3] += d[0] * displacement_px;
      b[4] += d[1] * displacement_px;
      rule.threshold_ = std::min(rule.threshold_, scorer.residual(b, r));
    }
  }
  return rule;
}

std::optional<std::string> LostRule::why_lost(const Eigen::VectorXd& b, const Eigen::Matrix2Xd& points,
                                              double error, bool texture_ok, cv::Size size) const {
  if (!b.allFinite() || !points.allFinite()) return std::string("the fit is not a number");
  if (b[5] <= 0) return std::string("the fit's scale is not positive");
  // Leaving the image: the centre of the face outside the frame, or most vertices outside.
  const Eigen::Vector2d c = points.rowwise().mean();
  int inside = 0;
  for (int i = 0; i < points.cols(); ++i)
    inside += points(0, i) >= 0 && points(0, i) < size.width && points(1, i) >= 0 && points(1, i) < size.height;
  if (c.x() < 0 || c.y() < 0 || c.x() >= size.width || c.y() >= size.height || 2 * inside < points.cols())
    return std::string("the face left the image");
  if (!texture_ok) return std::string("the frame has no texture under the fit (flat or black)");
  if (!(error <= threshold_)) return std::string("the error is above the lost threshold");
  return std::nullopt;
}

void LostRule::stamp(FrameRecord& rec) const {
  rec.lost_threshold = std::isfinite(threshold_) && threshold_ > 0 ? threshold_ : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace candide
