// The error and summary arithmetic of `candide eval` on hand-made cases: a known truth and
// a known estimate give known absolute errors; medians of odd and even counts; the start
// frame is left out of the statistics and lost frames are counted.
#include <gtest/gtest.h>

#include "candide/eval/tracking_errors.h"

using namespace candide;

namespace {

// A record and its projected vertices (which a record does not keep).
struct Fitted {
  FrameRecord rec;
  Eigen::Matrix2Xd vertices;
};

Fitted record(int frame, const Eigen::VectorXd& b, const Eigen::Matrix2Xd& points,
              FrameStatus status = FrameStatus::propagated, long evaluations = 0, double ms = 0) {
  Fitted r;
  r.rec.frame = frame;
  r.rec.b = b;
  r.rec.status = status;
  r.rec.evaluations = evaluations;
  r.rec.ms = ms;
  r.vertices = points;
  return r;
}

FrameErrors errors_of(const Fitted& truth, const Fitted& estimate) {
  return frame_errors(truth.rec, truth.vertices, estimate.rec, estimate.vertices);
}

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

Eigen::Matrix2Xd triangle(double dx, double dy) {
  Eigen::Matrix2Xd p(2, 3);
  p << 0 + dx, 10 + dx, 0 + dx, 0 + dy, 0 + dy, 10 + dy;
  return p;
}

}  // namespace

TEST(EvalErrors, KnownTruthAndEstimateGiveKnownErrors) {
  const Fitted truth = record(7, vec({10, -5, 3, 100, 120, 90, 0.1, -0.2}), triangle(0, 0));
  // Every vertex moved by (3, 4): 5 px each.
  const Fitted estimate =
      record(7, vec({11.5, -7, 3, 103, 116, 91.25, 0.15, -0.1}), triangle(3, 4), FrameStatus::lost, 321, 4.5);
  const FrameErrors e = errors_of(truth, estimate);
  const Eigen::VectorXd expected = vec({1.5, 2, 0, 3, 4, 1.25, 0.05, 0.1});
  ASSERT_EQ(e.abs_error.size(), expected.size());
  for (int i = 0; i < expected.size(); ++i) EXPECT_NEAR(e.abs_error[i], expected[i], 1e-12) << "parameter " << i;
  EXPECT_NEAR(e.vertex_px, 5.0, 1e-12);
  EXPECT_EQ(e.frame, 7);
  EXPECT_EQ(e.status, FrameStatus::lost);
  EXPECT_EQ(e.evaluations, 321);
  EXPECT_EQ(e.ms, 4.5);
}

TEST(EvalErrors, VertexErrorIsTheMeanOfTheDistances) {
  const Fitted truth = record(0, vec({0, 0, 0, 0, 0, 1}), triangle(0, 0));
  Eigen::Matrix2Xd moved = triangle(0, 0);
  moved(0, 0) += 6;  // one vertex 6 px off, one 8 px, one exact: mean 14/3
  moved(1, 1) -= 8;
  EXPECT_NEAR(errors_of(truth, record(0, truth.rec.b, moved)).vertex_px, 14.0 / 3.0, 1e-12);
}

TEST(EvalErrors, RotationErrorsGoTheShortWayRound) {
  const Fitted truth = record(0, vec({179, -170, 0, 0, 0, 1}), triangle(0, 0));
  const Fitted estimate = record(0, vec({-179, 170, 360, 0, 0, 1}), triangle(0, 0));
  const FrameErrors e = errors_of(truth, estimate);
  EXPECT_NEAR(e.abs_error[0], 2, 1e-9);
  EXPECT_NEAR(e.abs_error[1], 20, 1e-9);
  EXPECT_NEAR(e.abs_error[2], 0, 1e-9);
}

TEST(EvalErrors, SizesThatDoNotMatchAreRefused) {
  const Fitted truth = record(0, vec({0, 0, 0, 0, 0, 1, 0}), triangle(0, 0));
  EXPECT_THROW(errors_of(truth, record(0, vec({0, 0, 0, 0, 0, 1}), triangle(0, 0))), std::invalid_argument);
  EXPECT_THROW(errors_of(truth, record(0, truth.rec.b, Eigen::Matrix2Xd(2, 2))), std::invalid_argument);
}

TEST(EvalErrors, StatisticsOfOddAndEvenCounts) {
  const Statistics odd = statistics({2, 7, 4});
  EXPECT_EQ(odd.count, 3);
  EXPECT_DOUBLE_EQ(odd.mean, 13.0 / 3.0);
  EXPECT_DOUBLE_EQ(odd.median, 4);
  EXPECT_DOUBLE_EQ(odd.max, 7);
  // Sorted 1 1 3 4 5 9: the median of an even count is the mean of the middle two.
  const Statistics even = statistics({3, 1, 4, 1, 5, 9});
  EXPECT_DOUBLE_EQ(even.mean, 23.0 / 6.0);
  EXPECT_DOUBLE_EQ(even.median, 3.5);
  EXPECT_DOUBLE_EQ(even.max, 9);
  const Statistics none = statistics({});
  EXPECT_EQ(none.count, 0);
  EXPECT_EQ(none.mean, 0);
  EXPECT_EQ(none.median, 0);
  EXPECT_EQ(none.max, 0);
}

TEST(EvalErrors, SummaryLeavesOutTheStartAndCountsLostFrames) {
  const Eigen::VectorXd b0 = vec({0, 0, 0, 50, 50, 100, 0});
  std::vector<FrameErrors> errors;
  // Frame 0: the given start (key), with a large error that must not count.
  Fitted start = record(0, b0, triangle(0, 0), FrameStatus::key);
  start.rec.b[1] = 90;
  errors.push_back(errors_of(record(0, b0, triangle(0, 0)), start));
  const double ry[] = {1, 3, 2, 6};
  const FrameStatus status[] = {FrameStatus::propagated, FrameStatus::lost, FrameStatus::propagated, FrameStatus::lost};
  for (int f = 1; f <= 4; ++f) {
    Eigen::VectorXd b = b0;
    b[1] += ry[f - 1];
    b[6] -= 0.1 * f;
    errors.push_back(errors_of(record(f, b0, triangle(0, 0)),
                                  record(f, b, triangle(0, f), status[f - 1], 100 * f, 2.0 * f)));
  }
  const MethodSummary m = summarize(errors);
  EXPECT_EQ(m.frames, 4);
  ASSERT_EQ(m.parameters.size(), 7u);
  EXPECT_DOUBLE_EQ(m.parameters[1].mean, 3.0);     // (1 + 3 + 2 + 6) / 4
  EXPECT_DOUBLE_EQ(m.parameters[1].median, 2.5);   // sorted 1 2 3 6
  EXPECT_DOUBLE_EQ(m.parameters[1].max, 6.0);
  EXPECT_DOUBLE_EQ(m.parameters[0].max, 0.0);
  EXPECT_NEAR(m.parameters[6].mean, 0.25, 1e-12);  // 0.1 … 0.4
  EXPECT_NEAR(m.vertex_px.mean, 2.5, 1e-12);       // shifted 1 … 4 px
  EXPECT_NEAR(m.vertex_px.median, 2.5, 1e-12);
  EXPECT_NEAR(m.vertex_px.max, 4.0, 1e-12);
  EXPECT_EQ(m.parameters[1].worst_frame, 4);  // ry off by 6 at frame 4
  EXPECT_EQ(m.vertex_px.worst_frame, 4);
  EXPECT_EQ(m.parameters[6].worst_frame, 4);
  EXPECT_EQ(statistics({2, 9, 9, 1}, {5, 6, 7, 8}).worst_frame, 6);  // the first of a tie
  EXPECT_EQ(statistics({2, 9}).worst_frame, -1);                    // no frames given
  EXPECT_EQ(m.lost_frames, (std::vector<int>{2, 4}));
  EXPECT_DOUBLE_EQ(m.evaluations_per_frame, 250.0);  // (100 + 200 + 300 + 400) / 4
  EXPECT_DOUBLE_EQ(m.ms_per_frame, 5.0);
}

TEST(EvalErrors, ParameterNamesAndUnits) {
  EXPECT_EQ(parameter_names({"AUV11", "AUV5"}),
            (std::vector<std::string>{"rx", "ry", "rz", "tx", "ty", "scale", "AUV11", "AUV5"}));
  EXPECT_EQ(parameter_unit(0), "deg");
  EXPECT_EQ(parameter_unit(4), "px");
  EXPECT_EQ(parameter_unit(5), "px/unit");
  EXPECT_EQ(parameter_unit(6), "");
}
