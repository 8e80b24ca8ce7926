// The decoupled adapter (paper §5.2) and its parts: back-projection onto the mesh, feature
// tracking, and tracking a synthetic sequence rendered from a known trajectory.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "candide/adapt/decoupled_adapter.h"
#include "candide/adapt/mesh_backprojection.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "synthetic_scene.h"
#include "test_support.h"

using namespace candide;

namespace {

constexpr double kTwoPi = 6.283185307179586;

// A smooth head motion over `frames`: rotations swinging by up to ~2° a frame, the face
// drifting right and up, zooming a little, the mouth and brows moving.
Eigen::VectorXd trajectory(const ShapeBasis& basis, int t) {
  Eigen::VectorXd b(kPoseParams + basis.free_count());
  b[0] = 2 + 8 * std::sin(kTwoPi * t / 36);
  b[1] = -6 + 12 * std::sin(kTwoPi * t / 44 + 0.5);
  b[2] = 3 + 6 * std::sin(kTwoPi * t / 52 + 1.0);
  b[3] = 150 + 0.8 * t + 6 * std::sin(kTwoPi * t / 40);
  b[4] = 125 - 0.3 * t + 6 * std::sin(kTwoPi * t / 30);
  b[5] = 90 + 5 * std::sin(kTwoPi * t / 60);
  for (int j = 0; j < basis.free_count(); ++j) b[kPoseParams + j] = 0.15 + 0.1 * std::sin(kTwoPi * t / 25 + j);
  return b;
}

struct Sequence {
  const Model& model = test::real_model();
  ShapeBasis basis{model, default_animation_units()};
  test::SyntheticFace face{model};
  NormalizedImage image{model};
  std::vector<Eigen::VectorXd> truth;
  std::vector<cv::Mat> frames;
  TextureModel texture;
  // `noise`: σ of Gaussian sensor noise in grey levels, drawn afresh for every frame, so
  // that the tracked features jitter as in a camera's frames.
  explicit Sequence(int n, double noise = 0) {
    cv::RNG rng(11);
    for (int t = 0; t < n; ++t) {
      truth.push_back(trajectory(basis, t));
      cv::Mat frame = face.render(basis, truth.back());
      if (noise > 0) {
        cv::Mat n16(frame.size(), CV_16S);
        rng.fill(n16, cv::RNG::NORMAL, 0, noise);
        cv::Mat f16;
        frame.convertTo(f16, CV_16S);
        f16 += n16;
        f16.convertTo(frame, CV_8U);
      }
      frames.push_back(frame);
    }
    Eigen::VectorXf x;
    image.warp(frames[0], project_parameters(truth[0], basis), x);
    texture = TextureModel::train({x});  // the template of the first frame, as a sequence starts
  }
  // The pose's error in the image: the mean distance of the vertices (true AUs) projected
  // with the estimated pose from those projected with the true one.
  double pose_error_px(const Eigen::VectorXd& b, int t) const {
    const Eigen::VectorXd g = basis.shape(truth[t].tail(basis.free_count()));
    return (project(pose_of(b), g) - project(pose_of(truth[t]), g)).colwise().norm().mean();
  }
  // The animation's error in the image: the largest vertex displacement, at the true pose,
  // between the shapes of the estimated and the true AUs.
  double au_error_px(const Eigen::VectorXd& b, int t) const {
    const Pose p = pose_of(truth[t]);
    return (project(p, basis.shape(b.tail(basis.free_count()))) - project(p, basis.shape(truth[t].tail(basis.free_count()))))
        .colwise()
        .norm()
        .maxCoeff();
  }
};

struct TrackStats {
  double pose_px = 0, rotation_deg = 0, translation_px = 0, ms = 0, last_pose_px = 0, au_px = 0;
  double matches = 0, inliers = 0, evaluations = 0;
};

TrackStats track(const Sequence& s, bool texture_term, DecoupledSettings settings = {}) {
  TextureError error(s.basis, s.image, s.texture);
  settings.texture_term = texture_term;
  DecoupledAdapter adapter(error, settings);
  TrackStats st;
  Eigen::VectorXd b = s.truth[0];
  const int n = static_cast<int>(s.frames.size());
  for (int t = 1; t < n; ++t) {
    AdaptInput in;
    in.gray = &s.frames[t];
    in.previous_gray = &s.frames[t - 1];
    in.start = b;
    const AdaptResult r = adapter.adapt(in);
    EXPECT_EQ(r.status, AdaptStatus::converged);
    b = r.b;
    st.pose_px += s.pose_error_px(b, t);
    st.last_pose_px = s.pose_error_px(b, t);
    st.au_px += s.au_error_px(b, t);
    for (int i = 0; i < 3; ++i) st.rotation_deg += std::abs(b[i] - s.truth[t][i]) / 3;
    st.translation_px += std::hypot(b[3] - s.truth[t][3], b[4] - s.truth[t][4]);
    st.ms += r.ms;
    st.matches += r.matches;
    st.inliers += r.inliers;
    st.evaluations += r.evaluations;
  }
  for (double* v : {&st.au_px, &st.pose_px, &st.rotation_deg, &st.translation_px, &st.ms, &st.matches, &st.inliers, &st.evaluations})
    *v /= n - 1;
  return st;
}

void print(const char* label, const TrackStats& st) {
  std::cout << "decoupled, texture term " << label << ": mean pose error " << st.pose_px << " px (rotation "
            << st.rotation_deg << " deg, translation " << st.translation_px << " px), last frame " << st.last_pose_px << " px; AU error " << st.au_px << " px; " << st.matches
            << " matches, " << st.inliers << " inliers, " << st.evaluations << " evaluations, " << st.ms
            << " ms a frame\n";
}

// The mesh at typical parameters, for the back-projection tests.
struct TypicalMesh {
  const Model& model = test::real_model();
  ShapeBasis basis{model, default_animation_units()};
  Eigen::VectorXd b = test::typical_parameters(basis);
  Eigen::VectorXd g = basis.shape(b.tail(basis.free_count()));
  MeshBackprojection mesh{model, g, pose_of(b)};
};

}  // namespace

TEST(DecoupledBackprojection, AProjectedVertexReturnsThatVertex) {
  const TypicalMesh typical;
  const Model& model = typical.model;
  const Eigen::VectorXd &b = typical.b, &g = typical.g;
  const MeshBackprojection& mesh = typical.mesh;
  std::vector<char> used(model.vertex_count(), 0);
  for (const auto& t : model.triangles)
    for (int i : t) used[i] = 1;
  int exact = 0, hidden = 0;
  const Eigen::Vector3d r2 = rotation_matrix(pose_of(b)).row(2).transpose();
  for (int i = 0; i < model.vertex_count(); ++i) {
    if (!used[i]) continue;
    SurfacePoint sp;
    if (!mesh.locate(mesh.projected().col(i), sp)) {  // only on back faces: turned away
      ++hidden;
      continue;
    }
    const Eigen::Vector3d P = mesh.point(sp);
    if ((P - g.segment<3>(3 * i)).norm() < 1e-9) {
      ++exact;
    } else {  // something nearer the viewer covers it
      EXPECT_GT(sp.depth, r2.dot(g.segment<3>(3 * i))) << "vertex " << i;
      ++hidden;
    }
  }
  std::cout << "back-projection: " << exact << " vertices returned exactly, " << hidden << " hidden\n";
  EXPECT_GT(exact, 90);
  Eigen::Vector3d P;
  EXPECT_FALSE(mesh.backproject(Eigen::Vector2d(1, 1), P)) << "a frame corner is off the face";
}

// locate looks only at the faces of the point's grid cell: it must find what a scan of every
// front face finds — the nearest face containing the point, edges and vertices included —
// over a fine lattice of the mesh's box, its vertices and its edges' midpoints.
TEST(DecoupledBackprojection, LocatesTheNearestFrontFaceContainingThePoint) {
  const TypicalMesh typical;
  const Model& model = typical.model;
  const Eigen::VectorXd &b = typical.b, &g = typical.g;
  const MeshBackprojection& mesh = typical.mesh;
  const Eigen::Matrix2Xd& q = mesh.projected();
  const Eigen::Vector3d r2 = rotation_matrix(pose_of(b)).row(2).transpose();
  std::vector<Eigen::Vector2d> points;
  const double x0 = q.row(0).minCoeff() - 3, x1 = q.row(0).maxCoeff() + 3;
  const double y0 = q.row(1).minCoeff() - 3, y1 = q.row(1).maxCoeff() + 3;
  for (double y = y0; y <= y1; y += 0.7)
    for (double x = x0; x <= x1; x += 0.7) points.emplace_back(x, y);
  for (int t : mesh.front_triangles())
    for (int k = 0; k < 3; ++k) {
      const int i = model.triangles[t][k], j = model.triangles[t][(k + 1) % 3];
      points.push_back(q.col(i));
      points.push_back(0.5 * (q.col(i) + q.col(j)));
    }
  int inside = 0;
  for (const Eigen::Vector2d& p : points) {
    // The scan: every front face whose barycentric weights are all ≥ −1e-9; the nearest.
    double best = -HUGE_VAL;
    int best_face = -1;
    for (int t : mesh.front_triangles()) {
      const auto& v = model.triangles[t];
      Eigen::Matrix2d A;
      A << q.col(v[1]) - q.col(v[0]), q.col(v[2]) - q.col(v[0]);
      const Eigen::Vector2d w = A.inverse() * (p - q.col(v[0]));
      if (w.minCoeff() < -1e-9 || 1 - w.sum() < -1e-9) continue;
      const double z = (1 - w.sum()) * r2.dot(g.segment<3>(3 * v[0])) + w[0] * r2.dot(g.segment<3>(3 * v[1])) +
                       w[1] * r2.dot(g.segment<3>(3 * v[2]));
      if (z > best + 1e-9) {
        best = z;
        best_face = t;
      }
    }
    SurfacePoint sp;
    const bool found = mesh.locate(p, sp);
    ASSERT_EQ(found, best_face >= 0) << "point " << p.transpose();
    if (!found) continue;
    ++inside;
    EXPECT_NEAR(sp.depth, best, 1e-6) << "point " << p.transpose();
  }
  std::cout << "located " << inside << " of " << points.size() << " points\n";
  EXPECT_GT(inside, 1000);
}

TEST(DecoupledFeatures, TrackedPointsFollowTheKnownMotion) {
  Sequence s(2);
  const Eigen::VectorXd g0 = s.basis.shape(s.truth[0].tail(s.basis.free_count()));
  const MeshBackprojection mesh(s.model, g0, pose_of(s.truth[0]));
  FeatureTracker tracker;
  const TrackedFeatures f = tracker.track(s.frames[0], s.frames[1], s.model, mesh.projected(), mesh.front_triangles());
  EXPECT_GT(f.detected, 50);
  ASSERT_GT(f.current.size(), 30u);
  // Where each point truly went: its 3D point on the mesh (the AUs change little between
  // the two frames) under the second frame's pose.
  const Eigen::VectorXd g1 = s.basis.shape(s.truth[1].tail(s.basis.free_count()));
  std::vector<double> err;
  for (size_t k = 0; k < f.current.size(); ++k) {
    SurfacePoint sp;
    if (!mesh.locate(f.previous[k], sp)) continue;
    const auto& v = s.model.triangles[sp.triangle];
    Eigen::VectorXd P1 = Eigen::VectorXd::Zero(3);
    for (int j = 0; j < 3; ++j) P1 += sp.w[j] * g1.segment<3>(3 * v[j]);
    err.push_back((project(pose_of(s.truth[1]), P1).col(0) - f.current[k]).norm());
  }
  std::sort(err.begin(), err.end());
  std::cout << "tracker: " << f.detected << " corners, " << f.current.size() << " tracked, median error "
            << err[err.size() / 2] << " px\n";
  EXPECT_LT(err[err.size() / 2], 0.3);
}

TEST(DecoupledAdapter, TracksASyntheticSequenceBetterWithTheTextureTerm) {
  const Sequence s(60, 4.0);
  const TrackStats on = track(s, true), off = track(s, false);
  print("on ", on);
  print("off", off);
  EXPECT_LT(on.pose_px, off.pose_px);
  EXPECT_LT(on.pose_px, 1.5) << "the texture term keeps the pose on the face";
  EXPECT_GT(on.inliers, 30);
}

TEST(DecoupledAdapter, KeepsThePoseWithoutAPreviousFrameAndStillAdaptsTheUnits) {
  const Sequence s(1);
  TextureError error(s.basis, s.image, s.texture);
  DecoupledSettings settings;
  settings.texture_term = false;
  DecoupledAdapter adapter(error, settings);
  EXPECT_EQ(adapter.method(), Method::decoupled);
  EXPECT_EQ(adapter.name(), "decoupled");
  AdaptInput in;
  in.gray = &s.frames[0];
  in.start = s.truth[0];
  in.start.tail(s.basis.free_count()).array() += 0.1;
  const AdaptResult r = adapter.adapt(in);
  EXPECT_EQ(r.status, AdaptStatus::converged);
  EXPECT_EQ(r.matches, 0);
  EXPECT_TRUE(r.b.head(kPoseParams).isApprox(s.truth[0].head(kPoseParams)));
  EXPECT_GT(r.evaluations, 0);
  EXPECT_LT(r.error, error(in.start)) << "the AU step ran";
}

TEST(DecoupledAdapter, NeverThrowsOnEmptyOrBlankFrames) {
  const Sequence s(1);
  TextureError error(s.basis, s.image, s.texture);
  DecoupledAdapter adapter(error);
  const cv::Mat empty, black = cv::Mat::zeros(240, 320, CV_8UC1), color(240, 320, CV_8UC3, cv::Scalar(0));
  AdaptInput in;
  in.start = s.truth[0];
  in.gray = &empty;
  EXPECT_EQ(adapter.adapt(in).status, AdaptStatus::failed);
  in.gray = &color;
  EXPECT_EQ(adapter.adapt(in).status, AdaptStatus::failed);
  in.gray = &black;  // no corners, no texture: the previous pose, no crash
  in.previous_gray = &black;
  AdaptResult r = adapter.adapt(in);
  EXPECT_EQ(r.matches, 0);
  EXPECT_TRUE(r.b.head(kPoseParams).isApprox(s.truth[0].head(kPoseParams)));
  in.previous_gray = &empty;  // a broken neighbour is as good as none
  in.gray = &s.frames[0];
  r = adapter.adapt(in);
  EXPECT_EQ(r.status, AdaptStatus::converged);
}

TEST(DecoupledAdapter, StopsWhenCancelled) {
  const Sequence s(2);
  TextureError error(s.basis, s.image, s.texture);
  DecoupledAdapter adapter(error);
  CancelToken cancel;
  cancel.request();
  AdaptInput in;
  in.gray = &s.frames[1];
  in.previous_gray = &s.frames[0];
  in.start = s.truth[0];
  EXPECT_EQ(adapter.adapt(in, &cancel).status, AdaptStatus::cancelled);
}

// The anti-drift in one frame: started from a pose off by 1.5° and 1.5 px, the features
// alone carry the offset along (their 3D points come from the offset fit), while the
// texture term (Eq. 4 against the first frame's template) brings the pose back.
TEST(DecoupledAdapter, TextureTermPullsAnOffsetPoseBack) {
  const Sequence s(2);
  Eigen::VectorXd start = s.truth[0];
  start[0] += 1.5;
  start[1] -= 1.5;
  start[3] += 1.5;
  start[4] -= 1.5;
  double error[2];
  for (int on = 0; on < 2; ++on) {
    TextureError e(s.basis, s.image, s.texture);
    DecoupledSettings settings;
    settings.texture_term = on != 0;
    DecoupledAdapter adapter(e, settings);
    AdaptInput in;
    in.gray = &s.frames[1];
    in.previous_gray = &s.frames[0];
    in.start = start;
    error[on] = s.pose_error_px(adapter.adapt(in).b, 1);
  }
  std::cout << "offset start: pose error " << s.pose_error_px(start, 0) << " px -> " << error[0]
            << " px without the texture term, " << error[1] << " px with it\n";
  EXPECT_GT(error[0], 1.0);
  EXPECT_LT(error[1], 0.4);
}
