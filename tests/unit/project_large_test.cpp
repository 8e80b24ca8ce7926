// A 100 000-frame project round-trips exactly through save_project / load_project, its text
// is standard JSON that nlohmann::json reads to the same values, and values that JSON cannot
// hold (NaN, bytes that are not UTF-8) are refused at save time, not discovered at reopening.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "candide/io/project_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

Project long_project(int n) {
  Project p;
  p.media_path = "/data/a \"quoted\" folder/vidéo\\long.mp4";  // quotes, a backslash, UTF-8
  p.media_frame_count = n;
  p.media_hash = "sha256-1mib:" + std::string(64, 'd') + ":987654321";
  p.model_path = "/models/candide3.wfm";
  p.model_sha256 = std::string(64, 'e');
  p.sigma["Head height"] = -0.0375;
  p.sigma["Eyes width"] = 1e-7;
  p.adapter.method = Method::decoupled;
  p.adapter.error = "pca";
  p.adapter.free_units = {"AUV11", "AUV2"};
  p.trained_models_dir = "/models/trained\ttab";
  p.frames.resize(n);
  for (int f = 0; f < n; ++f) {
    ProjectFrame& pf = p.frames[f];
    pf.frame = f;
    pf.status = f % 97 == 0 ? FrameStatus::key : f % 1000 == 999 ? FrameStatus::lost : FrameStatus::propagated;
    pf.source = pf.status == FrameStatus::key ? RecordSource::person : RecordSource::exhaustive;
    pf.error = f % 13 == 0 ? std::numeric_limits<double>::quiet_NaN() : 1e-3 * f + std::sqrt(2.0);
    // Doubles with all their digits, tiny, huge and integral ones.
    pf.fit.pose = Pose{std::sin(f * 0.37) * 30, std::cos(f) * 1e-12, f % 5 == 0 ? 0.0 : -std::exp(f % 13),
                       180 + std::sin(f * 1e-3) * 0.1, 1e5 / (f + 1), 90.0 + f % 7};
    pf.fit.au["Jaw drop"] = std::sin(f * 1.7) / 3;
    pf.fit.au["Lip stretcher"] = -0.0;
  }
  return p;
}

void expect_same(double a, double b, const char* what, int frame) {
  if (std::isnan(a) && std::isnan(b)) return;
  ASSERT_EQ(a, b) << what << " of frame " << frame;
}

TEST(ProjectLarge, HundredThousandFramesRoundTripExactly) {
  const int n = 100000;
  const Project p = long_project(n);
  const std::string path = test::temp_dir("project_large") + "/long.json";
  save_project(path, p);
  const Project q = load_project(path);
  EXPECT_EQ(q.media_path, p.media_path);
  EXPECT_EQ(q.trained_models_dir, p.trained_models_dir);
  EXPECT_EQ(q.sigma, p.sigma);
  EXPECT_EQ(q.adapter.free_units, p.adapter.free_units);
  ASSERT_EQ(q.frames.size(), p.frames.size());
  for (int f = 0; f < n; ++f) {
    const ProjectFrame &a = p.frames[f], &b = q.frames[f];
    ASSERT_EQ(b.frame, f);
    ASSERT_EQ(b.status, a.status) << f;
    ASSERT_EQ(b.source, a.source) << f;
    expect_same(b.error, a.error, "error", f);
    expect_same(b.fit.pose.rx, a.fit.pose.rx, "rx", f);
    expect_same(b.fit.pose.ry, a.fit.pose.ry, "ry", f);
    expect_same(b.fit.pose.rz, a.fit.pose.rz, "rz", f);
    expect_same(b.fit.pose.tx, a.fit.pose.tx, "tx", f);
    expect_same(b.fit.pose.ty, a.fit.pose.ty, "ty", f);
    expect_same(b.fit.pose.scale, a.fit.pose.scale, "scale", f);
    ASSERT_EQ(b.fit.au, a.fit.au) << f;
  }
  // Saving what was loaded gives the same bytes: nothing drifts over save/load cycles.
  EXPECT_EQ(project_to_json_text(q), project_to_json_text(p));
}

TEST(ProjectLarge, TextIsJsonThatOtherReadersAgreeWith) {
  const Project p = long_project(300);
  const nlohmann::json j = nlohmann::json::parse(project_to_json_text(p));
  EXPECT_EQ(j.at("format_version").get<int>(), Project::kFormatVersion);
  EXPECT_EQ(j.at("media").at("path").get<std::string>(), p.media_path);
  ASSERT_EQ(j.at("frames").size(), 300u);
  const auto& f7 = j.at("frames").at(7);
  EXPECT_EQ(f7.at("fit").at("translation_px").at(1).get<double>(), p.frames[7].fit.pose.ty);
  EXPECT_EQ(f7.at("fit").at("au").at("Jaw drop").get<double>(), p.frames[7].fit.au.at("Jaw drop"));
  EXPECT_TRUE(j.at("frames").at(13).at("error").is_null()) << "an unscored frame is null, never NaN";
  EXPECT_TRUE(f7.at("fit").at("scale").is_number_float()) << "integral values still read as floating point";
}

TEST(ProjectLarge, RefusesWhatJsonCannotHold) {
  const std::string dir = test::temp_dir("project_refuse");
  Project p = long_project(20);
  p.frames[4].fit.pose.tx = std::numeric_limits<double>::quiet_NaN();
  test::expect_input_error([&] { save_project(dir + "/nan.json", p); }, dir + "/nan.json", "frame 4's translation");
  p = long_project(20);
  p.frames[3].fit.au["Jaw drop"] = std::numeric_limits<double>::infinity();
  test::expect_input_error([&] { save_project(dir + "/inf.json", p); }, dir + "/inf.json", "Jaw drop");
  p = long_project(20);
  p.media_path = "/data/latin1-\xe9.mp4";
  test::expect_input_error([&] { save_project(dir + "/bytes.json", p); }, dir + "/bytes.json", "not valid UTF-8");
  EXPECT_FALSE(std::filesystem::exists(dir + "/nan.json")) << "nothing is written when a save is refused";
}

}  // namespace
}  // namespace candide
