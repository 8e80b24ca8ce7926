// Propagation over a sequence of real files on disk (PNG frames rendered with a known
// trajectory): it tracks, it never overwrites a key frame, a black frame is lost and stops it.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "synthetic_scene.h"
#include "test_support.h"
#include "candide/texture/gray_image.h"
#include "candide/track/propagation.h"
#include "candide/track/tracking_models.h"

using namespace candide;

namespace {

// A smooth trajectory: a few degrees of yaw and roll, a drift in x, the jaw opening.
Eigen::VectorXd trajectory(const ShapeBasis& basis, int f) {
  Eigen::VectorXd b = test::typical_parameters(basis);
  b[1] += 1.5 * f;
  b[2] -= 0.8 * f;
  b[3] += 1.2 * f;
  b[kPoseParams + 0] = 0.04 * f;  // jaw drop
  return b;
}

struct Sequence {
  const Model& model = test::real_model();
  TrackingModels models{model, TrackerSettings{}};
  std::string dir;
  std::vector<Eigen::VectorXd> truth;
  Sequence(const std::string& name, int frames, int black_frame = -1) {
    dir = test::temp_dir(name);
    test::SyntheticFace face(model);
    for (int f = 0; f < frames; ++f) {
      truth.push_back(trajectory(models.basis, f));
      cv::Mat img = f == black_frame ? cv::Mat(face.background.size(), CV_8U, cv::Scalar(0))
                                     : face.render(models.basis, truth.back());
      char file[64];
      std::snprintf(file, sizeof file, "/%04d.png", f);
      cv::imwrite(dir + file, img);
    }
  }
  double vertex_error(const Eigen::VectorXd& b, int f) const {
    return (project_parameters(b, models.basis) - project_parameters(truth[f], models.basis)).colwise().norm().mean();
  }
};

struct PropagationRun {
  std::vector<FrameRecord> frames;
  PropagationSummary summary;
};

PropagationRun run(Sequence& s, int from, int to, const std::vector<int>& keys = {}) {
  auto source = open_frame_source(s.dir);
  cv::Mat bgr;
  source->read(from, bgr);
  const cv::Mat gray = to_gray(bgr);
  s.models.train({gray}, {s.truth[from]});
  TextureError scorer(s.models.basis, s.models.image, s.models.texture);
  TextureError error(s.models.basis, s.models.image, s.models.texture);
  auto adapter = s.models.make_adapter(error);
  LostRule lost = LostRule::from_accepted(scorer, {gray}, {s.truth[from]});
  PropagationRun r;
  r.frames.resize(source->frame_count());
  r.frames[from].b = s.truth[from];
  r.frames[from].status = FrameStatus::key;
  for (int k : keys) {
    r.frames[k].b = s.truth[k];
    r.frames[k].b[3] += 5;  // a person's fit, deliberately not the truth
    r.frames[k].status = FrameStatus::key;
    r.frames[k].source = RecordSource::person;
  }
  PropagationContext ctx{*source, *adapter, scorer, lost};
  r.summary = propagate(ctx, r.frames, from, to);
  return r;
}

}  // namespace

TEST(Propagation, TracksASmoothSequenceForward) {
  Sequence s("prop_forward", 12);
  PropagationRun r = run(s, 0, 11);
  EXPECT_EQ(r.summary.adapted, 11) << r.summary.stop_reason;
  for (int f = 1; f < 12; ++f) {
    EXPECT_EQ(r.frames[f].status, FrameStatus::propagated) << f;
    EXPECT_EQ(r.frames[f].source, RecordSource::exhaustive);
    EXPECT_GT(r.frames[f].evaluations, 0);
    EXPECT_LT(s.vertex_error(r.frames[f].b, f), 1.0) << "frame " << f;
  }
}

TEST(Propagation, TracksBackward) {
  Sequence s("prop_backward", 10);
  PropagationRun r = run(s, 9, 0);
  EXPECT_EQ(r.summary.adapted, 9) << r.summary.stop_reason;
  for (int f = 0; f < 9; ++f) EXPECT_LT(s.vertex_error(r.frames[f].b, f), 1.0) << "frame " << f;
}

TEST(Propagation, NeverOverwritesAKeyFrame) {
  Sequence s("prop_key", 10);
  // The person's fit at frame 6 is not the truth (run() shifts it): propagation must not touch it.
  PropagationRun r = run(s, 0, 9, {6});
  EXPECT_EQ(r.summary.stop_reason, "reached key frame 6");
  EXPECT_EQ(r.summary.last_frame, 5);
  EXPECT_EQ(r.frames[6].status, FrameStatus::key);
  EXPECT_EQ(r.frames[6].source, RecordSource::person);
  Eigen::VectorXd person = s.truth[6];
  person[3] += 5;
  EXPECT_EQ(r.frames[6].b, person);
  for (int f = 7; f < 10; ++f) EXPECT_EQ(r.frames[f].status, FrameStatus::none);
}

TEST(Propagation, BlackFrameIsLostAndStopsIt) {
  Sequence s("prop_black", 10, /*black_frame=*/5);
  PropagationRun r = run(s, 0, 9);
  EXPECT_EQ(r.summary.lost_frame, 5) << r.summary.stop_reason;
  EXPECT_EQ(r.frames[5].status, FrameStatus::lost);
  EXPECT_NE(r.summary.stop_reason.find("flat or black"), std::string::npos) << r.summary.stop_reason;
  for (int f = 1; f < 5; ++f) EXPECT_EQ(r.frames[f].status, FrameStatus::propagated);
  for (int f = 6; f < 10; ++f) EXPECT_EQ(r.frames[f].status, FrameStatus::none) << "propagated past a lost frame";
}

TEST(Propagation, CancelStopsBeforeTheNextFrame) {
  Sequence s("prop_cancel", 6);
  auto source = open_frame_source(s.dir);
  cv::Mat bgr;
  source->read(0, bgr);
  const cv::Mat gray = to_gray(bgr);
  s.models.train({gray}, {s.truth[0]});
  TextureError scorer(s.models.basis, s.models.image, s.models.texture);
  TextureError error(s.models.basis, s.models.image, s.models.texture);
  auto adapter = s.models.make_adapter(error);
  LostRule lost = LostRule::from_accepted(scorer, {gray}, {s.truth[0]});
  std::vector<FrameRecord> frames(6);
  frames[0].b = s.truth[0];
  CancelToken cancel;
  PropagationContext ctx{*source, *adapter, scorer, lost};
  auto summary = propagate(
      ctx, frames, 0, 5, [&](const PropagationProgress& p) { if (p.frame == 2) cancel.request(); }, &cancel);
  EXPECT_TRUE(summary.cancelled);
  EXPECT_EQ(summary.last_frame, 2);
  EXPECT_EQ(frames[3].status, FrameStatus::none);
}
