#pragma once
// What an evaluation measures, per frame and over a sequence: the absolute error of every
// parameter of b against the truth (the paper's Figure 6 measure: "the absolute value of
// the difference between the estimated value and its ground truth value"), the mean
// distance of the projected vertices to the true ones, and their mean, median and maximum.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "candide/core/parameter_names.h"
#include "candide/io/frame_table.h"

namespace candide {

struct FrameErrors {
  int frame = 0;
  FrameStatus status = FrameStatus::none;
  long evaluations = 0;
  double ms = 0;
  Eigen::VectorXd abs_error;  // |b̂_i − b_i| per parameter; rotations wrapped to [0°, 180°]
  double vertex_px = 0;       // mean over the vertices of ‖p̂_k − p_k‖
};

// `estimate` and its projected vertices must be of the truth's sizes (throws
// std::invalid_argument), unless it is a lost frame with no fit (re-detection found no face
// there): its errors are then NaN, and summaries count it lost without measuring it.
FrameErrors frame_errors(const FrameRecord& truth, const Eigen::Matrix2Xd& truth_vertices, const FrameRecord& estimate,
                         const Eigen::Matrix2Xd& estimate_vertices);

struct Statistics {
  double mean = 0, median = 0, max = 0;  // all 0 for no values
  int count = 0;
  int worst_frame = -1;  // the frame of the max (the first, on a tie); -1 for no values or no frames given
};
// The median of an even count is the mean of the two middle values. `frames`, when given, is
// the frame of each value (the same length), for worst_frame.
Statistics statistics(std::vector<double> values, const std::vector<int>& frames = {});

// The adapter it summarises is its MethodRun's (sequence_evaluation.h).
struct MethodSummary {
  int frames = 0;                      // frames given a fit (the start is given, not counted)
  std::vector<Statistics> parameters;  // per parameter of b
  Statistics vertex_px;
  std::vector<int> lost_frames;        // frames marked lost, with a fit or without
  double evaluations_per_frame = 0, ms_per_frame = 0;
};

// Over the frames the track fitted: every row but key frames (the start, given its truth)
// and lost frames without a fit.
MethodSummary summarize(const std::vector<FrameErrors>& errors);

}  // namespace candide
