// PCA texture model: recovers known modes, keeps the asked variance, saves and loads, and
// reconstructs the same when threads share it.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <atomic>
#include <random>
#include <thread>

#include "test_support.h"
#include "candide/io/texture_model_file.h"
#include "candide/texture/texture_model.h"
#include "candide/util/input_error.h"

using namespace candide;

namespace {
// Data with three known orthonormal modes of variances 9, 4, 1 plus faint noise.
struct KnownData {
  Eigen::MatrixXf modes;
  Eigen::VectorXf mean;
  std::vector<Eigen::VectorXf> samples;
  explicit KnownData(int n = 300, int m = 200) {
    std::mt19937 rng(5);
    std::normal_distribution<float> g(0, 1);
    Eigen::MatrixXf R(n, 3);
    for (int i = 0; i < R.size(); ++i) R.data()[i] = g(rng);
    modes = Eigen::HouseholderQR<Eigen::MatrixXf>(R).householderQ() * Eigen::MatrixXf::Identity(n, 3);
    mean = Eigen::VectorXf::NullaryExpr(n, [&]() { return g(rng); });
    const float sd[3] = {3, 2, 1};
    for (int s = 0; s < m; ++s) {
      Eigen::VectorXf x = mean;
      for (int k = 0; k < 3; ++k) x += sd[k] * g(rng) * modes.col(k);
      for (int i = 0; i < n; ++i) x[i] += 0.01f * g(rng);
      samples.push_back(x);
    }
  }
};
}  // namespace

TEST(TextureModel, RecoversKnownModes) {
  KnownData d;
  TextureModel tm = TextureModel::train(d.samples, 0.99);
  ASSERT_EQ(tm.mode_count(), 3);
  // The learnt subspace is the true one: the cosines of the principal angles are ~1.
  Eigen::JacobiSVD<Eigen::MatrixXf> svd(d.modes.transpose() * tm.modes());
  EXPECT_GT(svd.singularValues().minCoeff(), 0.999);
  // Eigenvalues near 9, 4, 1 (sampling error of 200 draws: ~10 %).
  EXPECT_NEAR(tm.eigenvalues()[0], 9, 1.5);
  EXPECT_NEAR(tm.eigenvalues()[1], 4, 0.8);
  EXPECT_NEAR(tm.eigenvalues()[2], 1, 0.25);
  EXPECT_TRUE((tm.modes().transpose() * tm.modes()).isApprox(Eigen::MatrixXf::Identity(3, 3), 1e-4f));
  // A sample in the model's span reconstructs almost exactly (Eq. 4's residual is tiny)…
  EXPECT_LT(tm.residual_error(d.samples[0]) / d.samples[0].size(), 1e-3);
  // … one outside it does not.
  Eigen::VectorXf off = d.samples[0];
  off[10] += 5;
  EXPECT_GT(tm.residual_error(off), 20);
}

TEST(TextureModel, VarianceFractionChoosesTheModeCount) {
  KnownData d;
  // 9/(9+4+1) = 64 %: one mode reaches half the variance, two modes 93 %.
  EXPECT_EQ(TextureModel::train(d.samples, 0.50).mode_count(), 1);
  EXPECT_EQ(TextureModel::train(d.samples, 0.85).mode_count(), 2);
  EXPECT_GE(TextureModel::train(d.samples, 0.85).variance_kept(), 0.85);
}

TEST(TextureModel, OneSampleIsTheMeanAlone) {
  Eigen::VectorXf x = Eigen::VectorXf::LinSpaced(50, -1, 1);
  TextureModel tm = TextureModel::train({x});
  EXPECT_EQ(tm.mode_count(), 0);
  Eigen::VectorXf xhat;
  tm.reconstruct(-x, xhat);
  EXPECT_TRUE(xhat.isApprox(x));  // template matching: x̂ is always the template
  EXPECT_NEAR(tm.residual_error(-x), (2 * x).squaredNorm(), 1e-3);
}

TEST(TextureModel, AModelOfOneFrameSavesAndLoads) {
  // "Train" on a single key frame gives the mean alone: its mode and eigenvalue arrays are
  // empty, with no storage (the GUI keeps and reopens exactly this; UBSan once caught the
  // reader copying into that null storage).
  Eigen::VectorXf x = Eigen::VectorXf::LinSpaced(42, -1, 1);
  TextureModel tm = TextureModel::train({x});
  tm.settings.width = 7;
  tm.settings.height = 6;
  const std::string dir = test::temp_dir("texture_model_one");
  save_texture_model(dir + "/m.bin", tm);
  TextureModel back = load_texture_model(dir + "/m.bin");
  EXPECT_EQ(back.mode_count(), 0);
  EXPECT_TRUE(back.mean().isApprox(x));
  EXPECT_EQ(back.training_size(), 1);
}

TEST(TextureModel, SaveLoadRoundTripAndBrokenFiles) {
  KnownData d(120, 40);
  TextureModel tm = TextureModel::train(d.samples, 0.95);
  tm.settings.width = 12;
  tm.settings.height = 10;
  const std::string dir = test::temp_dir("texture_model");
  save_texture_model(dir + "/m.bin", tm);
  TextureModel back = load_texture_model(dir + "/m.bin");
  EXPECT_EQ(back.mode_count(), tm.mode_count());
  EXPECT_TRUE(back.mean().isApprox(tm.mean()));
  EXPECT_TRUE(back.modes().isApprox(tm.modes()));
  EXPECT_EQ(back.settings.width, 12);
  EXPECT_EQ(back.training_size(), 40);
  const std::string bytes = test::read_text(dir + "/m.bin");
  test::write_text(dir + "/truncated.bin", bytes.substr(0, bytes.size() / 2));
  test::write_text(dir + "/junk.bin", "hello");
  EXPECT_THROW(load_texture_model(dir + "/truncated.bin"), InputError);
  EXPECT_THROW(load_texture_model(dir + "/junk.bin"), InputError);
  EXPECT_THROW(load_texture_model(dir + "/missing.bin"), InputError);
}

namespace {
// x̄ + X Xᵀ (x − x̄), written out (Eq. 3's reconstruction), to check reconstruct() against.
Eigen::VectorXf projected(const TextureModel& tm, const Eigen::VectorXf& x) {
  const Eigen::VectorXf xi = tm.modes().transpose() * (x - tm.mean());
  return tm.mean() + tm.modes() * xi;
}
}  // namespace

// Both ways reconstruct() holds the mode coefficients: on the stack (up to kStackModes modes)
// and, for a larger loaded model, on the heap; each gives Eq. 3's projection.
TEST(TextureModel, ReconstructionIsTheProjectionOntoTheModes) {
  KnownData d(300, 200);
  for (int max_modes : {3, TextureModel::kStackModes + 16}) {
    SCOPED_TRACE(max_modes);
    const TextureModel tm = TextureModel::train(d.samples, 1.0, max_modes);
    ASSERT_EQ(tm.mode_count(), max_modes);  // the noise gives modes past the three true ones
    Eigen::VectorXf off = d.samples[3];
    off[7] += 5;
    for (const Eigen::VectorXf* x : {&d.samples[1], &off}) {
      Eigen::VectorXf xhat;
      tm.reconstruct(*x, xhat);
      const Eigen::VectorXf want = projected(tm, *x);
      ASSERT_EQ(xhat.size(), want.size());
      EXPECT_LT((xhat - want).cwiseAbs().maxCoeff(), 1e-4f * want.cwiseAbs().maxCoeff());
    }
  }
}

// The tracking models are shared between threads (a GUI worker and the panel, the jobs of a
// batch), and reconstruct() is const: two threads reconstructing with one model at once get,
// bit for bit, what one thread gets alone. (Before, it wrote its coefficients into scratch
// inside the model, so one thread's ξ could be the other's.)
TEST(TextureModel, SharedModelReconstructsTheSameOnTwoThreadsAtOnce) {
  KnownData d(2000, 60);
  const TextureModel tm = TextureModel::train(d.samples, 1.0, 40);
  ASSERT_EQ(tm.mode_count(), 40);
  std::vector<Eigen::VectorXf> inputs;
  std::mt19937 rng(11);
  std::normal_distribution<float> g(0, 1);
  for (int i = 0; i < 32; ++i)
    inputs.push_back(d.samples[i] + Eigen::VectorXf::NullaryExpr(d.samples[i].size(), [&]() { return g(rng); }));
  std::vector<Eigen::VectorXf> alone(inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) tm.reconstruct(inputs[i], alone[i]);

  std::atomic<int> ready{0};
  std::atomic<int> mismatches[2] = {{0}, {0}};
  auto work = [&](int t) {
    ready.fetch_add(1);
    while (ready.load() < 2) {
    }  // both start together, so the calls overlap
    Eigen::VectorXf xhat;
    for (int round = 0; round < 40; ++round)
      for (size_t k = 0; k < inputs.size(); ++k) {
        const size_t i = t == 0 ? k : inputs.size() - 1 - k;  // the two threads on different inputs
        tm.reconstruct(inputs[i], xhat);
        if (!(xhat.array() == alone[i].array()).all()) mismatches[t].fetch_add(1);
      }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(mismatches[0].load(), 0);
  EXPECT_EQ(mismatches[1].load(), 0);
}
