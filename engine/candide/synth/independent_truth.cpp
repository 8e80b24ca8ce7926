#include "candide/synth/independent_truth.h"

#include <cmath>

#include "candide/adapt/ibug68_start.h"
#include "candide/geometry/fit.h"
#include "candide/synth/portable_random.h"
#include "candide/util/input_error.h"

namespace candide {

Eigen::VectorXd prior_shape(const Model& model, uint64_t seed) {
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.shape_units.size()));
  if (seed == 0) return sigma;
  PortableRandom random(seed);
  for (Eigen::Index j = 0; j < sigma.size(); ++j) {
    double z;
    do z = random.normal();
    while (std::abs(z) > 2);
    sigma[j] = kShapeUnitSpread * z;
  }
  return sigma;
}

Eigen::VectorXd independent_truth_start(const IndependentTruth& truth, const Pose& photo_pose, const ShapeBasis& basis) {
  Fit fit;
  fit.pose = photo_pose;
  fit.pose.rx = truth.pitch;
  fit.pose.ry = truth.yaw;
  fit.pose.rz = 0;
  fit.au = truth.au;
  try {
    check_given_units(fit, basis);
  } catch (const InputError& e) {
    std::string why = e.what();
    const std::string fit_words = "The fit gives";
    if (why.rfind(fit_words, 0) == 0) why = "--truth-au gives" + why.substr(fit_words.size());
    else if (why.rfind("The fit names", 0) == 0) why = "--truth-au names" + why.substr(std::string("The fit names").size());
    throw InputError(why);
  }
  return fit_to_parameters(fit, basis);
}

}  // namespace candide
