// The project reader's two ways in (io/project_file.cpp): the one-pass scan that takes a
// tidy project (io/project_fast_scan.h), and the checked streaming parse that takes any
// other JSON; both must give the same project, and the scan must hand anything unusual on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "candide/io/project_fast_scan.h"
#include "candide/io/project_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

Project tracked_project() {
  Project p;
  p.media_path = "/data/clip.mp4";
  p.media_frame_count = 50;
  p.media_hash = "sha256-1mib:abc:123";
  p.model_path = "/data/candide3.wfm";
  p.sigma["Head height"] = 0.0125;
  for (int f = 0; f < 40; ++f) {
    ProjectFrame pf;
    pf.frame = f;
    pf.status = f == 0 ? FrameStatus::key : f == 39 ? FrameStatus::lost : FrameStatus::propagated;
    pf.source = f == 0 ? RecordSource::person : RecordSource::exhaustive;
    if (f > 0) pf.error = 100 + 25 * std::sin(f * 0.1);
    if (f > 0) pf.lost_threshold = 180.0 + 1.0 / 7;  // the run's, as a track writes it
    if (f % 5 == 1) pf.review = 0.01 * f;
    pf.fit.pose = Pose{3 * std::sin(f * 0.3), -5e-7 * f, 0.1 * f, 180 + 1.0 / 3 * f, 144, 95 + 1e-9 * f};
    pf.fit.au["Jaw drop"] = 0.3 * std::sin(f);
    pf.fit.au["Lip corner depressor"] = -0.125;
    p.frames.push_back(pf);
  }
  return p;
}

void expect_same(const Project& a, const Project& b) {
  EXPECT_EQ(a.media_path, b.media_path);
  EXPECT_EQ(a.sigma, b.sigma);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t i = 0; i < a.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const ProjectFrame &x = a.frames[i], &y = b.frames[i];
    EXPECT_EQ(x.frame, y.frame);
    EXPECT_EQ(x.status, y.status);
    EXPECT_EQ(x.source, y.source);
    EXPECT_TRUE((std::isnan(x.error) && std::isnan(y.error)) || x.error == y.error);
    EXPECT_TRUE((std::isnan(x.lost_threshold) && std::isnan(y.lost_threshold)) || x.lost_threshold == y.lost_threshold);
    EXPECT_TRUE((std::isnan(x.review) && std::isnan(y.review)) || x.review == y.review);
    EXPECT_EQ(x.fit.pose.rx, y.fit.pose.rx);
    EXPECT_EQ(x.fit.pose.ry, y.fit.pose.ry);
    EXPECT_EQ(x.fit.pose.tx, y.fit.pose.tx);
    EXPECT_EQ(x.fit.pose.scale, y.fit.pose.scale);
    EXPECT_EQ(x.fit.au, y.fit.au);
  }
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// The scan reads the status words through core's parse_frame_status: every status the
// writer can write comes back as itself.
TEST(ProjectFastScan, ReadsEveryStatusWord) {
  const FrameStatus all[] = {FrameStatus::none,       FrameStatus::key,  FrameStatus::adapted,
                             FrameStatus::propagated, FrameStatus::lost, FrameStatus::redetected};
  Project p = tracked_project();
  for (size_t i = 0; i < p.frames.size(); ++i) p.frames[i].status = all[i % 6];
  nlohmann::json header;
  std::vector<ProjectFrame> frames;
  ASSERT_TRUE(scan_project_text(project_to_json_text(p), header, frames));
  ASSERT_EQ(frames.size(), p.frames.size());
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i].status, all[i % 6]) << "frame " << i;
}

TEST(ProjectFastScan, TakesOurWritersProjectAndReadsWhatTheCheckedParseReads) {
  const Project p = tracked_project();
  const std::string text = project_to_json_text(p);
  nlohmann::json header;
  std::vector<ProjectFrame> frames;
  ASSERT_TRUE(scan_project_text(text, header, frames)) << "the writer's own output takes the fast path";
  EXPECT_EQ(frames.size(), 40u);
  EXPECT_EQ(header.at("media").at("frame_count"), 50);
  const Project fast = project_from_json_text(text, "p.json");
  expect_same(fast, p);
  // An escape in one string sends the whole text to the checked parse: the same project.
  const std::string escaped = replaced(text, "\"person\"", "\"p\\u0065rson\"");
  EXPECT_FALSE(scan_project_text(escaped, header, frames));
  expect_same(project_from_json_text(escaped, "p.json"), p);
  // So does a key the scan does not know (the checked reader ignores it) and a number with
  // an exponent where the scan wants an integer.
  const std::string extra = replaced(text, "\"frame\": 7,", "\"frame\": 7, \"note\": [1, {\"a\": 2}],");
  EXPECT_FALSE(scan_project_text(extra, header, frames));
  expect_same(project_from_json_text(extra, "p.json"), p);
  const std::string exponent = replaced(text, "\"frame\": 7,", "\"frame\": 7e0,");
  EXPECT_FALSE(scan_project_text(exponent, header, frames));
  EXPECT_THROW(project_from_json_text(exponent, "p.json"), InputError) << "7e0 is not an integer to the checked reader";
}

TEST(ProjectFastScan, BrokenTextsGetTheCheckedReadersSentences) {
  const std::string text = project_to_json_text(tracked_project());
  auto refused = [](const std::string& t) {
    try {
      project_from_json_text(t, "p.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted";
    return std::string();
  };
  EXPECT_NE(refused(replaced(text, "\"frame\": 7,", "\"frame\": 6,")).find("lists frame 6 twice"), std::string::npos);
  EXPECT_NE(refused(replaced(text, "\"frame\": 7,", "\"frame\": 70,")).find("outside the media's 50 frames"),
            std::string::npos);
  EXPECT_NE(refused(replaced(text, "\"status\": \"lost\"", "\"status\": \"gone\"")).find("unknown status 'gone'"),
            std::string::npos);
  EXPECT_NE(refused(text.substr(0, text.size() / 2)).find("not valid JSON"), std::string::npos);
  EXPECT_NE(refused(replaced(text, "\"lost_threshold\": 180.", "\"lost_threshold\": -180."))
                .find("a lost threshold that is not a positive finite number"),
            std::string::npos);
  EXPECT_NE(refused(replaced(text, "\"format_version\": 1", "\"format_version\": 2")).find("format version 2"),
            std::string::npos);
  // A fit value beyond any fit: fit_from_json's sentence, through the checked parse.
  const std::string huge = replaced(text, "\"scale\": 95.0", "\"scale\": 1e300");
  EXPECT_NE(refused(huge).find("beyond any fit"), std::string::npos) << refused(huge);
}

// A lost frame the track gave no fit (re-detection found no face there) is kept, with
// "fit": null, and both readers give it back without one; any other frame must have a fit.
TEST(ProjectFastScan, ALostFrameWithoutAFitIsKeptAndOnlyALostOne) {
  Project p = tracked_project();
  ProjectFrame& gap = p.frames[39];  // lost
  gap.has_fit = false;
  gap.fit = Fit();
  gap.source = RecordSource::redetect;
  gap.error = gap.lost_threshold = std::numeric_limits<double>::quiet_NaN();
  const std::string text = project_to_json_text(p);
  EXPECT_NE(text.find("\"fit\": null, \"frame\": 39"), std::string::npos);
  nlohmann::json header;
  std::vector<ProjectFrame> frames;
  ASSERT_TRUE(scan_project_text(text, header, frames)) << "the writer's own output takes the fast path";
  EXPECT_FALSE(frames[39].has_fit);
  EXPECT_TRUE(frames[38].has_fit);
  const Project back = project_from_json_text(text, "p.json");
  expect_same(back, p);
  EXPECT_FALSE(back.frames[39].has_fit);
  // The checked parse (an escape sends the text there) reads it alike.
  const std::string escaped = replaced(text, "\"person\"", "\"p\\u0065rson\"");
  EXPECT_FALSE(scan_project_text(escaped, header, frames));
  EXPECT_FALSE(project_from_json_text(escaped, "p.json").frames[39].has_fit);
  // A propagated frame with no fit is refused, in the checked reader's sentence.
  const std::string unfitted = replaced(text, "\"fit\": null, \"frame\": 39, \"source\": \"redetect\", \"status\": \"lost\"",
                                        "\"fit\": null, \"frame\": 39, \"source\": \"redetect\", \"status\": \"propagated\"");
  EXPECT_FALSE(scan_project_text(unfitted, header, frames));
  try {
    project_from_json_text(unfitted, "p.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gives frame 39 no fit, but only a lost frame may have none"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace candide
