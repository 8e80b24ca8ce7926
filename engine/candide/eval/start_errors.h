#pragma once
// The start's own errors (`candide eval`, issue 23): how far the fit a start path makes for
// frame 0 is from frame 0's truth, parameter by parameter and over the vertices. Measured
// twice: the start as its path made it (what `track --detect` gives a user who has no trained
// model), and the fit the tracks start from (the same after the exhaustive refinement that
// `--start detect` and `haar` run against the texture model trained at the true fits).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "candide/eval/ground_truth_sequence.h"
#include "candide/eval/tracking_errors.h"
#include "candide/model/model.h"

namespace candide {

struct StartError {
  FrameErrors errors;        // frame 0: |b − b_true| per parameter, the mean vertex distance in px
  double vertex_fraction = 0;  // errors.vertex_px over frame 0's true eye-centre distance
};

// Frame 0's fit b (over the truth's AUs; empty: the true fit) under σ `sigma` (model order;
// empty: the true σ) against frame 0's truth.
StartError start_error(const GroundTruthSequence& sequence, const Model& model, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& sigma);

// The same for an error already measured (a run's frame 0).
StartError start_error(const GroundTruthSequence& sequence, const FrameErrors& frame0);

// One line: "rx 1.20 ry 0.35 rz 0.10 deg, AUs at most 0.290 (AUV11), vertices 3.10 px (0.0810 d)".
std::string start_error_text(const StartError& e, const std::vector<std::string>& au_codes);

}  // namespace candide
