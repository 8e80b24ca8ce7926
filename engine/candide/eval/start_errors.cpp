#include "candide/eval/start_errors.h"

#include <cstdio>

#include "candide/geometry/projection.h"

#include "candide/eval/face_relative_errors.h"
#include "candide/geometry/record_vertices.h"

namespace candide {

StartError start_error(const GroundTruthSequence& sequence, const FrameErrors& frame0) {
  StartError e;
  e.errors = frame0;
  e.vertex_fraction = frame0.vertex_px / eye_centre_distance(sequence.truth.vertices[0]);
  return e;
}

StartError start_error(const GroundTruthSequence& sequence, const Model& model, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& sigma) {
  const FrameRecord& truth = sequence.truth.rows[0];
  ShapeBasis basis(model, sequence.truth.au_codes);
  basis.set_shape_parameters(sigma.size() ? sigma : sequence.sigma);
  FrameRecord start = truth;
  if (b.size()) start.b = b;
  return start_error(sequence, frame_errors(truth, sequence.truth.vertices[0], start, record_vertices(start, basis)));
}

std::string start_error_text(const StartError& e, const std::vector<std::string>& au_codes) {
  const Eigen::VectorXd& a = e.errors.abs_error;
  char buf[240];
  std::snprintf(buf, sizeof buf, "rx %.2f ry %.2f rz %.2f deg", a[0], a[1], a[2]);
  std::string text = buf;
  if (!au_codes.empty()) {
    Eigen::Index worst = 0;
    a.tail(static_cast<Eigen::Index>(au_codes.size())).maxCoeff(&worst);
    std::snprintf(buf, sizeof buf, ", AUs at most %.3f (%s)", a[kPoseParams + worst], au_codes[worst].c_str());
    text += buf;
  }
  std::snprintf(buf, sizeof buf, ", vertices %.2f px (%.4f d)", e.errors.vertex_px, e.vertex_fraction);
  return text + buf;
}

}  // namespace candide
