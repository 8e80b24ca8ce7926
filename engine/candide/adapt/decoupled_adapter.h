#pragma once
// The decoupled adaptation of the paper's §5.2 (its Figure 3): the head pose first, from
// feature points tracked out of the previous frame and given 3D coordinates on the previous
// fit's mesh, by RANSAC over the 2D–3D matches; the texture consistency measure (Eq. 4)
// then chooses among the best pose hypotheses and the previous pose and refines the pose,
// so that the pose cannot drift; last, the animation units alone by the §5.1 search with
// the modified error (Eq. 7).
#include "candide/adapt/adapter.h"
#include "candide/adapt/exhaustive_search.h"
#include "candide/adapt/feature_tracker.h"
#include "candide/adapt/ransac_pose.h"

namespace candide {

// The §5.1 search as the animation step uses it. It starts from the previous frame's α,
// which is rarely more than a few hundredths from the answer, so 5 values over Δ = 0.2
// (the same 0.05 grid as 9 over 0.4) suffice: on the unit tests' synthetic sequence they
// give the AU and pose errors of 11 values over 0.4 at half the evaluations. A larger move
// takes more steps, since the exploration repeats while e decreases.
ExhaustiveSettings decoupled_animation_settings();

struct DecoupledSettings {
  int features = 100;            // Shi–Tomasi corners asked for in the previous frame
  int ransac_iterations = 200;   // minimal 4-point samples
  double threshold_px = 2.0;     // RANSAC inlier distance
  bool texture_term = true;      // Eq. 4 choice and refinement of the pose (the anti-drift)
  unsigned seed = 1;             // RANSAC's std::mt19937 seed: runs repeat exactly
  int hypotheses = 3;            // best RANSAC poses offered to the texture term
  int min_matches = 8;           // fewer 2D–3D matches (or inliers): keep the previous pose
  double forward_backward_px = 1.0;
  // The pose refinement on Eq. 4 is a compass search: ± a step on each pose parameter,
  // taking any decrease; when none, the steps halve (`refine_halvings` times).
  double refine_rotation_deg = 1.0;
  double refine_translation_px = 1.0;
  double refine_scale_fraction = 0.01;
  int refine_halvings = 2;
  int refine_max_evaluations = 150;
  // The animation step (§5.1 search); pose_free and the error kind are forced (AUs, Eq. 7).
  ExhaustiveSettings animation = decoupled_animation_settings();
};

class DecoupledAdapter : public Adapter {
 public:
  // `error` carries the texture model (Eq. 4) and is shared with the animation step.
  DecoupledAdapter(TextureError& error, DecoupledSettings settings = {});
  Method method() const override { return Method::decoupled; }
  // Needs `previous_gray` to track features; without it (or with too few matches) the
  // previous pose is kept, refined on Eq. 4 when the texture term is on, and the AUs are
  // still adapted. A missing or non-grey current frame gives status `failed` and b = start.
  // `matches` and `inliers` of the result report the pose step; `error` is the final Eq. 7
  // error; `error_history` holds, with the texture term, the Eq. 4 error of the chosen
  // pose before and after its refinement, then the animation step's Eq. 7 errors.
  AdaptResult adapt(const AdaptInput& input, const CancelToken* cancel = nullptr) override;

  const DecoupledSettings& settings() const { return settings_; }

 private:
  // x̂_{f−1} for Eq. 7 into reference_: the caller's, else reconstructed at b in the
  // previous frame, else the model's mean.
  void take_reference(const AdaptInput& input, const Eigen::VectorXd& b, bool have_previous);
  // The RANSAC pose hypotheses (best first) from features tracked out of the previous frame;
  // none when too few matches or inliers. Fills result.matches and result.inliers.
  RansacPoseResult pose_hypotheses(const AdaptInput& input, const Eigen::VectorXd& b, AdaptResult& result);
  // Moves b's pose to the chosen hypothesis: with the texture term, the one (or the previous
  // pose) of least Eq. 4 error, refined on the texture; without, the best-supported one.
  void choose_pose(const AdaptInput& input, const RansacPoseResult& ransac, Eigen::VectorXd& b, AdaptResult& result,
                   const CancelToken* cancel);
  // The compass search on Eq. 4 over the pose of b; returns e at the result.
  double refine_pose_on_texture(Eigen::VectorXd& b, double e, const CancelToken* cancel);

  TextureError& error_;
  DecoupledSettings settings_;
  FeatureTracker tracker_;
  ExhaustiveSearch animation_;
  Eigen::VectorXf reference_;  // x̂_{f−1} for Eq. 7
};

}  // namespace candide
