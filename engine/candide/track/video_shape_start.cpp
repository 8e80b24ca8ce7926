#include "candide/track/video_shape_start.h"

#include <algorithm>
#include <cmath>

#include "candide/adapt/ibug68_start.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/model/ibug68_mapping.h"
#include "candide/fit/shape_from_landmarks.h"

namespace candide {

std::vector<int> shape_sample_frames(int start, int count, double seconds, double fps, int frame_count, bool backward) {
  std::vector<int> out;
  if (count < 1 || start < 0 || start >= frame_count) return out;
  if (!(fps > 0)) fps = 25;
  const int available = backward ? start : frame_count - 1 - start;  // frames beyond the start
  const int span = std::min(available, static_cast<int>(std::lround(seconds * fps)));
  const int step = backward ? -1 : 1;
  out.push_back(start);
  for (int i = 1; i < count; ++i) {
    const int offset = static_cast<int>(std::lround(double(i) * span / std::max(1, count - 1)));
    const int f = start + step * offset;
    if (offset > 0 && std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  }
  return out;
}

namespace {

// A frame's points as the fit over many frames takes them: each weighted as the one-frame
// start weighs them when it reads the pitch and yaw (the jaw contour, a silhouette that slides
// over the face as it turns, left out: adapt/ibug68_start.h), its pose and AUs starting from
// its own one-frame fit under the mean shape.
LandmarkFrame landmark_frame(const ShapeBasis& mean_shape, const Eigen::Matrix2Xd& points) {
  LandmarkFrame lf;
  lf.points = points;
  lf.weights = ibug68_rotation_weights();
  lf.start = fit_ibug68(mean_shape, points, false).b;
  return lf;
}

}  // namespace

VideoShape shape_from_first_frames(const ShapeBasis& basis, FrameSource& source, const std::vector<int>& frames,
                                   const Eigen::Matrix2Xd& start_points) {
  ShapeBasis mean_shape = basis;
  mean_shape.set_shape_parameters(Eigen::VectorXd::Zero(basis.shape_parameters().size()));
  VideoShape out;
  std::vector<LandmarkFrame> points{landmark_frame(mean_shape, start_points)};
  out.frames.push_back(frames.front());
  for (size_t i = 1; i < frames.size(); ++i) {
    cv::Mat bgr;
    if (!source.read(frames[i], bgr) || bgr.empty()) continue;
    const auto found = shared_landmark_detector().detect(bgr);
    if (!found) continue;
    points.push_back(landmark_frame(mean_shape, found->points));
    out.frames.push_back(frames[i]);
  }
  ShapeFitSettings settings;
  settings.blend = ibug68_blend_matrix(basis.vertex_count());
  settings.prior = Eigen::VectorXd::Zero(basis.shape_parameters().size());
  // The one-frame start's prior (adapt/ibug68_start.h) at the frames' mean scale, counted once:
  // more frames weigh more against it.
  double scale = 0;
  for (const LandmarkFrame& lf : points) scale += (*lf.start)[5] / points.size();
  settings.pull = ibug68_shape_pull(scale);
  // Each frame's pose and AUs under the one-frame start's own prior (pitch and units near an
  // upright, closed face: adapt/ibug68_start.h), so σ does not trade with a pitched reading.
  settings.frame_prior = ibug68_start_prior(scale);
  const ShapeFitResult r = fit_shape_to_frames(mean_shape, points, settings);
  out.sigma = r.sigma;
  out.units_at_bound = r.units_at_bound;
  out.start_b = r.b.front();
  return out;
}

std::optional<VideoShape> video_shape_start(const ShapeBasis& basis, FrameSource& source, int start,
                                            const Eigen::Matrix2Xd& start_points, int count, bool backward) {
  if (count <= 1 || start_points.cols() == 0) return std::nullopt;
  const std::vector<int> frames =
      shape_sample_frames(start, count, kShapeSeconds, source.fps(), source.frame_count(), backward);
  if (frames.empty()) return std::nullopt;  // a start outside the media
  return shape_from_first_frames(basis, source, frames, start_points);
}

}  // namespace candide
