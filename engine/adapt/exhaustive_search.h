#pragma once
// The locally exhaustive and directed search of the paper's §5.1.
//  Exploration: at each step, for every free parameter i, evaluate N equispaced values in
//  [b_i − Δ_i/2, b_i + Δ_i/2] with the others held; take the single (i, value) with the
//  largest decrease of e; repeat while e decreases (T steps).
//  Search: along b_μ = b^T + μ (b^T − b⁰) for n_refi sampled μ.
// Evaluations per frame: n = dim(b)·N·T + n_refi (the paper's 538 for 12·11·4 + 10).
#include "adapt/adapter.h"

namespace candide {

struct ExhaustiveSettings {
  double rotation_range_deg = 12;   // Δ for θx, θy, θz (the paper's)
  double translation_range_px = 13; // Δ for tx, ty (the paper's)
  // Δ for the scale, as a fraction of the current scale: ±5 % covers a frame-to-frame
  // zoom well beyond what a talking head does, at a step (1 %) below the translation
  // step's effect on a 100-pixel face.
  double scale_range_fraction = 0.10;
  // Δ for every AU, in unit values: their useful ranges span about 1.5, so 0.4 is a quarter
  // of it per step, at a resolution of 0.04.
  double au_range = 0.4;
  int values = 11;          // N
  int max_steps = 60;       // a bound on T, for safety on a frame far from the start
  int refinement_values = 10;  // n_refi
  ErrorKind error = ErrorKind::previous;
  bool pose_free = true;    // false: only the AUs move (the decoupled adapter's second step)
};

class ExhaustiveSearch : public Adapter {
 public:
  ExhaustiveSearch(TextureError& error, ExhaustiveSettings settings = {});
  std::string name() const override { return "exhaustive"; }
  AdaptResult adapt(const AdaptInput& input, const CancelToken* cancel = nullptr) override;

  const ExhaustiveSettings& settings() const { return settings_; }
  // Δ_i for parameter i at b.
  double range_of(int i, const Eigen::VectorXd& b) const;
  int last_steps() const { return last_steps_; }  // T of the last frame

 private:
  TextureError& error_;
  ExhaustiveSettings settings_;
  int last_steps_ = 0;
};

// Sets the error function's reference for Eq. 7 from the input (shared by the adapters).
void prepare_error(TextureError& error, const AdaptInput& input, ErrorKind kind);

}  // namespace candide
