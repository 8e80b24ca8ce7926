#include "candide/eval/tracking_errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "candide/geometry/projection.h"

namespace candide {

namespace {
// |a − b| for angles in degrees, the short way round: 359° and 1° are 2° apart.
double angle_difference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}
}  // namespace

FrameErrors frame_errors(const FrameRecord& truth, const Eigen::Matrix2Xd& truth_vertices, const FrameRecord& estimate,
                         const Eigen::Matrix2Xd& estimate_vertices) {
  FrameErrors e;
  e.frame = estimate.frame;
  e.status = estimate.status;
  e.evaluations = estimate.evaluations;
  e.ms = estimate.ms;
  if (estimate.b.size() == 0 && estimate.status == FrameStatus::lost) {  // lost with no fit: nothing to measure
    e.abs_error = Eigen::VectorXd::Constant(truth.b.size(), std::numeric_limits<double>::quiet_NaN());
    e.vertex_px = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  if (estimate.b.size() != truth.b.size() || estimate_vertices.cols() != truth_vertices.cols() ||
      truth.b.size() < kPoseParams)
    throw std::invalid_argument("frame_errors: the estimate and the truth have different sizes");
  e.abs_error = (estimate.b - truth.b).cwiseAbs();
  for (int i = 0; i < 3; ++i) e.abs_error[i] = angle_difference(estimate.b[i], truth.b[i]);
  e.vertex_px =
      truth_vertices.cols() > 0 ? (estimate_vertices - truth_vertices).colwise().norm().mean() : 0.0;
  return e;
}

Statistics statistics(std::vector<double> values, const std::vector<int>& frames) {
  Statistics s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  if (frames.size() == values.size())
    s.worst_frame = frames[std::max_element(values.begin(), values.end()) - values.begin()];
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / s.count;
  std::sort(values.begin(), values.end());
  const size_t mid = values.size() / 2;
  s.median = values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
  s.max = values.back();
  return s;
}

MethodSummary summarize(const std::vector<FrameErrors>& errors) {
  MethodSummary m;
  const int dim = errors.empty() ? 0 : static_cast<int>(errors.front().abs_error.size());
  std::vector<std::vector<double>> per_parameter(dim);
  std::vector<double> vertex;
  std::vector<int> frames;
  double evaluations = 0, ms = 0;
  for (const FrameErrors& e : errors) {
    if (e.status == FrameStatus::key) continue;
    if (e.status == FrameStatus::lost) m.lost_frames.push_back(e.frame);
    if (std::isnan(e.vertex_px)) continue;  // lost with no fit: counted lost, not measured
    ++m.frames;
    frames.push_back(e.frame);
    for (int i = 0; i < dim; ++i) per_parameter[i].push_back(e.abs_error[i]);
    vertex.push_back(e.vertex_px);
    evaluations += double(e.evaluations);
    ms += e.ms;
  }
  for (auto& values : per_parameter) m.parameters.push_back(statistics(std::move(values), frames));
  m.vertex_px = statistics(std::move(vertex), frames);
  if (m.frames > 0) {
    m.evaluations_per_frame = evaluations / m.frames;
    m.ms_per_frame = ms / m.frames;
  }
  return m;
}

}  // namespace candide
