#pragma once
// The locally exhaustive and directed search of the paper's §5.1.
//  Exploration: at each step, for every free parameter i, evaluate N equispaced values in
//  [b_i − Δ_i/2, b_i + Δ_i/2] with the others held; take the single (i, value) with the
//  largest decrease of e; repeat while e decreases (T steps).
//  Search: along b_μ = b^T + μ (b^T − b⁰) for n_refi sampled μ.
// Evaluations per frame of those two stages: n = dim(b)·N·T + n_refi (the paper's 538 for
// 12·11·4 + 10).
//
// The default adds, after those two stages, a coarse-to-fine polish the paper does not have
// (see ExhaustiveSettings); paper_exhaustive_settings() is §5.1 as written. The windows, the
// spacings of both presets and why they differ: engine/README.md, "Exhaustive search".
#include "candide/adapt/adapter.h"
#include "candide/adapt/exhaustive_search_scores.h"
#include "candide/adapt/exploration_directions.h"

namespace candide {

struct ExhaustiveSettings {
  double rotation_range_deg = 12;   // Δ for θx, θy, θz (the paper's)
  double translation_range_px = 13; // Δ for tx, ty (the paper's)
  // Δ for the scale, as a fraction of the current scale: ±5 % covers a frame-to-frame
  // zoom well beyond what a talking head does. Its spacing Δ/(N−1) (1.67 % of s at the
  // default N = 7, 1 % at the paper's 11) changes the width of a 100-pixel face by less
  // than the translation spacing moves it (1.67 px against 2.17 px; 1 px against 1.3 px).
  double scale_range_fraction = 0.10;
  // Δ for every AU, in unit values: their useful ranges span about 1.5, so 0.4 is a quarter
  // of it per step, at a spacing of 0.067 (N = 7; 0.04 at N = 11) that the fine levels
  // take down to 0.0083.
  double au_range = 0.4;
  // N. The paper uses 11 (its 538-evaluation example; "10 or 20" in its text). With the
  // fine levels below the first sweep only has to land within a value's spacing of the
  // minimum, so 7 (2° and 2.2 px apart) does, at 7/11 of the cost per step.
  int values = 7;
  int max_steps = 60;       // a bound on T (and on each fine level's steps), for safety
  int refinement_values = 10;  // n_refi
  ErrorKind error = ErrorKind::previous;
  bool pose_free = true;    // false: only the AUs move (the decoupled adapter's second step)

  // Beyond the paper. After the search stage, the exploration runs again `fine_levels`
  // times, each level spacing its values half as far apart as the level before (level ℓ:
  // Δ_i/(N−1)/2^ℓ) and sweeping `fine_values` of them about b (the centre, already scored,
  // is not evaluated again). The paper's single grid stops within a spacing (1.2° at N = 11)
  // of the minimum, or farther where parameters are coupled; halving the first sweep's 2°
  // (N = 7) three times reaches 0.25°, and each level's Newton step (below) goes past its
  // grid. `fine_cyclic`: at the fine levels each parameter's best value is taken as soon as
  // it is found (one sweep moves every parameter that can improve) instead of the single
  // best change per sweep; a level ends with a sweep that moves nothing.
  // The levels run only with the pose free (the decoupled adapter's AU step keeps the paper's
  // stages alone; see exhaustive_search.cpp for why).
  int fine_levels = 3;
  int fine_values = 3;
  bool fine_cyclic = true;
  // After a fine-level sweep that moved b from b_s, try b + (b − b_s) again, up to this many
  // times while it lowers e (a pattern move, as in Hooke and Jeeves' search): where the
  // error's valley runs across the swept directions a sweep moves each parameter by at most
  // one spacing, and the move that succeeded is most often the one to repeat. 0: none.
  int fine_pattern_moves = 3;
  // A level's last sweep, which moves nothing, has scored b ± h_i·d_i along every direction:
  // from those the gradient by central differences, and with the Gauss–Newton curvature
  // 2JᵀJ of the error's residual (Eq. 7 and Eq. 4 are sums of squares; J the residual's
  // change along each direction, by central differences of 2·dim(b) warps once a frame, at
  // the first level's end) a Newton step to the quadratic model's minimum, taken at most two
  // spacings far along any direction, scored once and kept if e drops. The cross terms of
  // JᵀJ are what a sweep cannot see: the coupled valleys it creeps along one spacing a sweep.
  bool fine_newton_step = true;
  // What the exploration sweeps: the parameters (the paper's), or rotations compensated by
  // the translation and scale that keep the mesh in place (exploration_directions.h).
  ExplorationBasis basis = ExplorationBasis::decorrelated;
  // Score each point once per frame (exhaustive_search_scores.h): the same path and result
  // at fewer warps. Off in the paper's preset, whose evaluations are its n = dim(b)·N·T + n_refi.
  bool reuse_scores = true;
};

// §5.1 exactly as the paper describes it: N = 11, the parameters themselves, the two
// stages and nothing after them (n = dim(b)·N·T + n_refi).
ExhaustiveSettings paper_exhaustive_settings();

class ExhaustiveSearch : public Adapter {
 public:
  ExhaustiveSearch(TextureError& error, ExhaustiveSettings settings = {});
  Method method() const override { return Method::exhaustive; }
  AdaptResult adapt(const AdaptInput& input, const CancelToken* cancel = nullptr) override;

  const ExhaustiveSettings& settings() const { return settings_; }
  // Δ_i for parameter i at b.
  double range_of(int i, const Eigen::VectorXd& b) const;
  int last_steps() const { return last_steps_; }            // T of the last frame
  int last_fine_steps() const { return last_fine_steps_; }  // sweeps of its fine levels
  int last_pattern_points() const { return last_pattern_points_; }  // pattern moves it tried
  int last_newton_points() const { return last_newton_points_; }    // Newton steps it tried
  int last_jacobian_warps() const { return last_jacobian_warps_; }  // warps for J (not evaluations)
  // The points the last frame's search scored (the paper's count of evaluations), and how
  // many of them had been scored earlier in that frame and so cost no new evaluation.
  long last_points() const { return last_points_; }
  long last_reused() const { return scores_.hits(); }

 private:
  // One exploration with windows window_scale·Δ_i and N values per parameter; updates b and
  // e and returns the steps taken (the last, which found no decrease, counted).
  // `first_stage`: the paper's stage 1 (every value scored, the centre included, so e(b⁰)
  // comes out of the first sweep; the best single change per step). Otherwise a fine level.
  int explore(Eigen::VectorXd& b, double& e, bool first_stage, double window_scale, int N,
              const CancelToken* cancel, AdaptResult& result);
  // The pattern moves after a fine sweep that took b from `from`: b + (b − from), repeated
  // while e decreases, at most settings_.fine_pattern_moves points.
  void pattern_moves(const Eigen::VectorXd& from, Eigen::VectorXd& b, double& e);
  // The Newton step after a fine sweep about b that moved nothing: `below` and `above` hold
  // e(b ∓ spacing_i·d_i) for the directions d_i (D's columns), NaN where an AU was clamped.
  void newton_step(const Eigen::MatrixXd& D, const Eigen::VectorXd& below, const Eigen::VectorXd& above,
                   const Eigen::VectorXd& spacing, int first, Eigen::VectorXd& b, double& e);
  // curvature_ = 2JᵀJ at b, per unit of each direction; false if a texture was flat.
  bool measure_curvature(const Eigen::MatrixXd& D, const Eigen::VectorXd& spacing, int first,
                         const Eigen::VectorXd& b);
  // e(b): from the frame's scores when settings_.reuse_scores, else a new evaluation.
  double score(const Eigen::VectorXd& b) {
    ++last_points_;
    return settings_.reuse_scores ? scores_(b) : error_(b);
  }

  TextureError& error_;
  ExhaustiveSettings settings_;
  ScoredPoints scores_;
  int last_steps_ = 0;
  int last_fine_steps_ = 0;
  int last_pattern_points_ = 0;
  int last_newton_points_ = 0;
  int last_jacobian_warps_ = 0;
  long last_points_ = 0;
  // The frame's Gauss–Newton curvature (empty until measured) and the buffers it is made from.
  Eigen::MatrixXd curvature_, jacobian_;
  Eigen::VectorXf plus_, minus_;
};

// Sets the error function's reference for Eq. 7 from the input (shared by the adapters).
void prepare_error(TextureError& error, const AdaptInput& input, ErrorKind kind);

}  // namespace candide
