#pragma once
// One interface for the three adapters (engine/README.md, "The adapters"): take a frame, the
// neighbour's fit and the models, return a fit with its error, the number of error evaluations and
// a status.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "candide/core/adapter_names.h"
#include "candide/texture/texture_error.h"
#include "candide/util/cancel.h"

namespace candide {

struct AdaptInput {
  const cv::Mat* gray = nullptr;           // the frame to fit, 8-bit grey
  const cv::Mat* previous_gray = nullptr;  // the neighbour frame the start fit belongs to (decoupled)
  Eigen::VectorXd start;                   // b of the neighbour (or an initial guess)
  // x̂_{f−1}: the reconstruction at the neighbour's fit, the reference of Eq. 7. When null,
  // an adapter asked for Eq. 7 computes it from `previous_gray` and `start`, or uses Eq. 4.
  const Eigen::VectorXf* previous_reconstruction = nullptr;
};

enum class AdaptStatus { converged, cancelled, failed };

struct AdaptResult {
  Eigen::VectorXd b;
  double error = 0;        // e(b) with the adapter's error function
  long evaluations = 0;    // error evaluations this frame
  double ms = 0;           // wall time this frame
  AdaptStatus status = AdaptStatus::converged;
  std::vector<double> error_history;  // error after each step: error curves for free
  int matches = 0, inliers = 0;       // decoupled adapter: feature matches and RANSAC inliers
};

class Adapter {
 public:
  virtual ~Adapter() = default;
  // Which adapter this is; its name (options, reports) is to_string(method()).
  virtual Method method() const = 0;
  std::string name() const { return to_string(method()); }
  virtual AdaptResult adapt(const AdaptInput& input, const CancelToken* cancel = nullptr) = 0;
};

// Keeps b valid: AUs inside their ranges, scale positive.
void clamp_parameters(Eigen::VectorXd& b, const ShapeBasis& basis);

}  // namespace candide
