// The project file (engine/README.md, "The project file"): a round trip keeps every field, a save
// keeps the previous version as .bak, and broken projects are refused with one sentence naming the
// problem.
#include <filesystem>

#include "candide/io/project_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

Project sample_project() {
  Project p;
  p.media_path = "/data/franck.mp4";
  p.media_frame_count = 100;
  p.media_hash = "sha256-1mib:abc:123";
  p.model_path = "/data/candide3.wfm";
  p.model_sha256 = std::string(64, 'a');
  p.sigma["Head height"] = 0.25;
  p.adapter.method = Method::aam;
  p.adapter.error = "pca";
  p.adapter.free_units = {"AUV0", "AUV11"};
  ProjectFrame f;
  f.frame = 3;
  f.status = FrameStatus::key;
  f.source = RecordSource::person;
  f.fit.pose = Pose{1, -2, 3, 150.5, 120.25, 110};
  f.fit.au["Jaw drop"] = 0.4;
  p.frames.push_back(f);
  f.frame = 4;
  f.status = FrameStatus::propagated;
  f.source = RecordSource::exhaustive;
  f.error = 12.5;
  p.frames.push_back(f);
  return p;
}

std::string expect_refused(const std::string& text) {
  try {
    project_from_json_text(text, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

TEST(ProjectFile, RoundTripKeepsEveryField) {
  const Project p = sample_project();
  const Project q = project_from_json_text(project_to_json_text(p), "p.json");
  EXPECT_EQ(q.media_path, p.media_path);
  EXPECT_EQ(q.media_frame_count, 100);
  EXPECT_EQ(q.media_hash, p.media_hash);
  EXPECT_EQ(q.model_sha256, p.model_sha256);
  EXPECT_DOUBLE_EQ(q.sigma.at("Head height"), 0.25);
  EXPECT_EQ(q.adapter.method, Method::aam);
  EXPECT_EQ(q.adapter.error, "pca");
  EXPECT_EQ(q.adapter.free_units, p.adapter.free_units);
  ASSERT_EQ(q.frames.size(), 2u);
  EXPECT_EQ(q.frames[0].status, FrameStatus::key);
  EXPECT_TRUE(std::isnan(q.frames[0].error)) << "an unscored frame stays unscored";
  EXPECT_DOUBLE_EQ(q.frames[1].error, 12.5);
  EXPECT_DOUBLE_EQ(q.frames[1].fit.pose.ty, 120.25);
  EXPECT_DOUBLE_EQ(q.frames[1].fit.au.at("Jaw drop"), 0.4);
  EXPECT_EQ(project_to_json_text(q), project_to_json_text(p));
}

TEST(ProjectFile, SaveIsAtomicAndKeepsABackup) {
  const std::string dir = test::temp_dir("project_file");
  const std::string path = dir + "/p.json";
  Project p = sample_project();
  save_project(path, p);
  p.frames.pop_back();
  save_project(path, p);
  EXPECT_EQ(load_project(path).frames.size(), 1u);
  EXPECT_EQ(load_project(path + ".bak").frames.size(), 2u) << "the previous version is the backup";
}

TEST(ProjectFile, RefusesBrokenProjectsWithOneSentence) {
  const std::string good = project_to_json_text(sample_project());
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_NE(expect_refused(good.substr(0, good.size() / 2)).find("not valid JSON"), std::string::npos);
  EXPECT_NE(expect_refused(edit("\"format_version\": 1", "\"format_version\": 7")).find("format version 7"),
            std::string::npos);
  EXPECT_NE(expect_refused(edit("\"status\": \"key\"", "\"status\": \"maybe\"")).find("unknown status 'maybe'"),
            std::string::npos);
  EXPECT_NE(expect_refused(edit("\"frame\": 4", "\"frame\": 3")).find("twice"), std::string::npos);
  EXPECT_NE(expect_refused(edit("\"frame\": 4", "\"frame\": 400")).find("outside"), std::string::npos);
  EXPECT_NE(expect_refused(edit("\"method\": \"aam\"", "\"method\": \"magic\"")).find("unknown adapter"),
            std::string::npos);
  EXPECT_NE(expect_refused(edit("\"scale\": 110", "\"scale\": -1")).find("scale"), std::string::npos);
  for (const std::string& msg : {expect_refused("[]"), expect_refused(edit("\"media\"", "\"medium\""))}) {
    EXPECT_NE(msg.find("p.json"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(ProjectFile, Sha256MatchesKnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(std::string(1000, 'a')).size(), 64u);
}

}  // namespace
}  // namespace candide

namespace candide {
namespace {

// Every setting a track ran with travels in the project, so reopening it runs the same thing;
// a project written before these settings were recorded reads with the defaults.
TEST(ProjectFile, RecordsTheSearchAndTheDecoupledSettings) {
  Project p = sample_project();
  p.adapter.method = Method::decoupled;
  p.adapter.search = "paper";
  p.adapter.features = 321;
  p.adapter.ransac_iterations = 77;
  p.adapter.ransac_threshold_px = 1.25;
  p.adapter.texture_term = false;
  const Project q = project_from_json_text(project_to_json_text(p), "p.json");
  EXPECT_EQ(q.adapter.search, "paper");
  EXPECT_EQ(q.adapter.features, 321);
  EXPECT_EQ(q.adapter.ransac_iterations, 77);
  EXPECT_EQ(q.adapter.ransac_threshold_px, 1.25);
  EXPECT_FALSE(q.adapter.texture_term);

  Project o = sample_project();
  o.adapter = ProjectAdapter();
  std::string old = project_to_json_text(o);
  const size_t a = old.find("\"decoupled\": {"), b = old.find("}, ", a);
  old.erase(a, b + 3 - a);
  old.erase(old.find(", \"search\": \"default\""), std::string(", \"search\": \"default\"").size());
  ASSERT_EQ(old.find("search"), std::string::npos) << old;
  const Project d = project_from_json_text(old, "old.json");
  EXPECT_EQ(d.adapter.search, "default");
  EXPECT_EQ(d.adapter.features, 100);
  EXPECT_TRUE(d.adapter.texture_term);

  std::string bad = project_to_json_text(p);
  bad.replace(bad.find("\"search\": \"paper\""), 17, "\"search\": \"fast\"");
  EXPECT_THROW(project_from_json_text(bad, "bad.json"), InputError);
}

}  // namespace
}  // namespace candide
