#include "candide/adapt/decoupled_adapter.h"


#include "candide/adapt/mesh_backprojection.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/util/stopwatch.h"

namespace candide {

namespace {

ExhaustiveSettings animation_only(ExhaustiveSettings s) {
  s.pose_free = false;            // §5.2: the pose is decided; only α moves
  s.error = ErrorKind::previous;  // Eq. 7
  return s;
}

FeatureSettings feature_settings(const DecoupledSettings& s) {
  FeatureSettings f;
  f.max_features = s.features;
  f.forward_backward_px = s.forward_backward_px;
  return f;
}

bool usable(const cv::Mat* m) { return m && !m->empty() && m->type() == CV_8UC1; }

}  // namespace

ExhaustiveSettings decoupled_animation_settings() {
  ExhaustiveSettings s = animation_only({});
  s.values = 5;
  s.au_range = 0.2;
  return s;
}

DecoupledAdapter::DecoupledAdapter(TextureError& error, DecoupledSettings settings)
    : error_(error), settings_(settings), tracker_(feature_settings(settings)),
      animation_(error, animation_only(settings.animation)) {}

double DecoupledAdapter::refine_pose_on_texture(Eigen::VectorXd& b, double e, const CancelToken* cancel) {
  double step[kPoseParams] = {settings_.refine_rotation_deg, settings_.refine_rotation_deg,
                              settings_.refine_rotation_deg, settings_.refine_translation_px,
                              settings_.refine_translation_px, settings_.refine_scale_fraction * b[5]};
  int evaluations = 0;
  Eigen::VectorXd trial = b;
  for (int level = 0; level <= settings_.refine_halvings; ++level) {
    // Parameters tried in a row at the current b without a decrease: once all have been, the
    // level is done, so a sweep's tail already tried at this b (after the last move of the
    // sweep before) is not evaluated again.
    int unchanged = 0;
    bool improved = true;
    while (improved && evaluations < settings_.refine_max_evaluations && !cancelled(cancel)) {
      improved = false;
      for (int i = 0; i < kPoseParams && unchanged < kPoseParams; ++i) {
        ++unchanged;
        for (double sign : {1.0, -1.0}) {
          trial = b;
          trial[i] += sign * step[i];
          const double et = error_(trial);
          ++evaluations;
          if (et < e) {
            e = et;
            b = trial;
            improved = true;
            unchanged = 0;
            break;
          }
        }
      }
    }
    for (double& s : step) s *= 0.5;
  }
  return e;
}

void DecoupledAdapter::take_reference(const AdaptInput& input, const Eigen::VectorXd& b, bool have_previous) {
  // x̂_{f−1}, the reference of Eq. 7, is taken at the start fit in the previous frame —
  // before the pose step moves b.
  if (input.previous_reconstruction) {
    reference_ = *input.previous_reconstruction;
  } else if (have_previous) {
    Eigen::VectorXf x;
    error_.set_frame(*input.previous_gray);
    error_.texture(b, x);
    error_.model().reconstruct(x, reference_);
  } else {
    reference_ = error_.model().mean();
  }
}

RansacPoseResult DecoupledAdapter::pose_hypotheses(const AdaptInput& input, const Eigen::VectorXd& b,
                                                   AdaptResult& result) {
  // 2D points tracked into this frame, 3D points on the previous fit's mesh.
  const ShapeBasis& basis = error_.basis();
  const Eigen::VectorXd g = basis.shape(b.tail(basis.free_count()));
  const MeshBackprojection mesh(basis.model(), g, pose_of(b));
  const TrackedFeatures tracked =
      tracker_.track(*input.previous_gray, *input.gray, basis.model(), mesh.projected(), mesh.front_triangles());
  Eigen::Matrix2Xd image(2, tracked.current.size());
  Eigen::Matrix3Xd points(3, tracked.current.size());
  int m = 0;
  for (size_t k = 0; k < tracked.current.size(); ++k) {
    Eigen::Vector3d P;
    if (!mesh.backproject(tracked.previous[k], P)) continue;  // off the mesh after erosion rounding
    image.col(m) = tracked.current[k];
    points.col(m) = P;
    ++m;
  }
  result.matches = m;
  RansacPoseResult ransac;
  if (m < std::max(4, settings_.min_matches)) return ransac;
  RansacSettings rs;
  rs.iterations = settings_.ransac_iterations;
  rs.threshold_px = settings_.threshold_px;
  rs.hypotheses = settings_.texture_term ? settings_.hypotheses : 1;
  rs.seed = settings_.seed;
  ransac = estimate_pose_ransac(image.leftCols(m), points.leftCols(m), rs);
  if (ransac.ok) result.inliers = ransac.hypotheses[0].inliers;
  if (result.inliers < std::max(4, settings_.min_matches)) ransac.hypotheses.clear();  // not trusted
  return ransac;
}

void DecoupledAdapter::choose_pose(const AdaptInput& input, const RansacPoseResult& ransac, Eigen::VectorXd& b,
                                   AdaptResult& result, const CancelToken* cancel) {
  const ShapeBasis& basis = error_.basis();
  if (!settings_.texture_term) {
    if (ransac.hypotheses.empty()) return;
    set_pose(b, ransac.hypotheses[0].pose);
    clamp_parameters(b, basis);
    return;
  }
  // Anti-drift (§5.2): the texture consistency measure (Eq. 4) picks among the best
  // hypotheses and the previous pose, then refines the pose. The features only say how
  // the face moved since the last fit; the texture model says where the face is.
  error_.set_kind(ErrorKind::pca);
  error_.set_frame(*input.gray);
  double best = error_(b);  // the previous pose
  Eigen::VectorXd trial = b;
  const Eigen::VectorXd kept = b;
  for (const PoseHypothesis& h : ransac.hypotheses) {
    trial = kept;
    set_pose(trial, h.pose);
    clamp_parameters(trial, basis);
    const double e = error_(trial);
    if (e < best) {
      best = e;
      b = trial;
    }
  }
  result.error_history.push_back(best);
  result.error_history.push_back(refine_pose_on_texture(b, best, cancel));
}

AdaptResult DecoupledAdapter::adapt(const AdaptInput& input, const CancelToken* cancel) {
  const Stopwatch clock;
  const ShapeBasis& basis = error_.basis();
  AdaptResult result;
  result.b = input.start;
  auto finish = [&](AdaptResult& r) -> AdaptResult& {
    r.ms = clock.ms();
    return r;
  };
  if (!usable(input.gray) || input.start.size() != kPoseParams + basis.free_count()) {
    result.status = AdaptStatus::failed;
    return finish(result);
  }
  const long count0 = error_.evaluations();
  Eigen::VectorXd b = input.start;
  clamp_parameters(b, basis);
  const bool have_previous = usable(input.previous_gray) && input.previous_gray->size() == input.gray->size();
  take_reference(input, b, have_previous);

  // 1. Pose, from the tracked features by RANSAC, checked on the texture.
  const RansacPoseResult ransac = have_previous ? pose_hypotheses(input, b, result) : RansacPoseResult{};
  if (cancelled(cancel)) {
    result.status = AdaptStatus::cancelled;
    return finish(result);
  }
  choose_pose(input, ransac, b, result, cancel);
  if (cancelled(cancel)) {
    result.b = b;
    result.status = AdaptStatus::cancelled;
    result.evaluations = error_.evaluations() - count0;
    return finish(result);
  }

  // 2. Animation: α alone by the §5.1 search on Eq. 7, the pose held.
  AdaptInput animation_input;
  animation_input.gray = input.gray;
  animation_input.previous_gray = input.previous_gray;
  animation_input.start = b;
  animation_input.previous_reconstruction = &reference_;
  AdaptResult animation = animation_.adapt(animation_input, cancel);
  result.b = animation.b;
  result.error = animation.error;
  result.status = animation.status;
  result.error_history.insert(result.error_history.end(), animation.error_history.begin(),
                              animation.error_history.end());
  result.evaluations = error_.evaluations() - count0;
  return finish(result);
}

}  // namespace candide
