// A track interrupted part-way and resumed gives what the uninterrupted track gives, record for
// record (engine/README.md, "Tracking": resume is an input of the one track call). The project
// has a person's key frames outside the range, so the template and the lost rule learn from
// them (the start frame and the key frames nearest it); the media is franck.mp4's first 40
// frames with frames 15–19 black, so the track is lost at 15, re-detection finds no face on
// 16–19 and restarts at 20. The run is interrupted as a killed run leaves its project (what it
// had saved, no CSV) before the loss, inside the re-detection and after the restart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "black_span_folder.h"
#include "candide/io/frame_table.h"
#include "candide/io/project_file.h"
#include "test_support.h"

namespace candide {
namespace {

namespace fs = std::filesystem;

// The line of the report with the counts up to the flagged ones ("lost 5, redetected 1,
// flagged for review 0"): the review checks' count after it is what this process ran.
std::string counts_line(const std::string& out) {
  const size_t at = out.find("lost ");
  if (at == std::string::npos) return "";
  const size_t end = out.find(" (review checks", at);
  return out.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

std::string tracked_line(const std::string& out) {
  const size_t at = out.find("tracked ");
  if (at == std::string::npos) return "";
  return out.substr(at, out.find(" frames", at) - at);
}

bool same_number(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(TrackResume, InterruptedAndResumedEqualsUninterruptedWithKeyFrames) {
  const std::string dir = test::temp_dir("track_resume_keys");
  const std::string frames = test::folder_with_black_span(dir);
  // A person's fits on frames 0 and 2 (a track's fits, accepted as key frames); the track
  // runs over 5:40, so they bound nothing but are the accepted frames nearest its start.
  auto r = test::run_candide("track " + frames + " --detect --frames 0:3 --project " + dir + "/seed.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project seed = test::key_frames_project(load_project(dir + "/seed.json"), {0, 2}, {0, 2});
  ASSERT_EQ(seed.frames.size(), 2u);
  save_project(dir + "/whole.json", seed);

  const std::string common = " --detect --save-every 4";
  r = test::run_candide("track " + frames + common + " --frames 5:40 -o " + dir + "/whole.csv --project " + dir +
                        "/whole.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string whole_out = r.out;
  ASSERT_NE(counts_line(whole_out).find("lost 5, redetected 1"), std::string::npos) << whole_out;
  const FrameTable whole = read_frame_table(dir + "/whole.csv");
  const Project whole_project = load_project(dir + "/whole.json");

  // Killed after frame 10 (before the loss), 17 (inside the re-detection after it) and 27.
  for (int last : {10, 17, 27}) {
    SCOPED_TRACE("interrupted after frame " + std::to_string(last));
    const std::string part = dir + "/part" + std::to_string(last);
    save_project(part + ".json", seed);
    r = test::run_candide("track " + frames + common + " --frames 5:" + std::to_string(last + 1) + " --project " + part +
                          ".json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = test::run_candide("track " + frames + common + " --resume --frames 5:40 -o " + part + ".csv --project " + part +
                          ".json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("resumed from saved frame " + std::to_string(last)), std::string::npos) << r.out;
    EXPECT_EQ(tracked_line(r.out), tracked_line(whole_out)) << r.out;
    EXPECT_EQ(counts_line(r.out), counts_line(whole_out)) << r.out;

    const FrameTable resumed = read_frame_table(part + ".csv");
    ASSERT_EQ(resumed.rows.size(), whole.rows.size());
    for (size_t i = 0; i < whole.rows.size(); ++i) {
      SCOPED_TRACE("row " + std::to_string(i) + ", frame " + std::to_string(whole.rows[i].frame));
      const FrameRecord &a = resumed.rows[i], &b = whole.rows[i];
      EXPECT_EQ(a.frame, b.frame);
      EXPECT_EQ(to_string(a.status), to_string(b.status));
      EXPECT_EQ(to_string(a.source), to_string(b.source));
      EXPECT_EQ(a.b.size(), b.b.size()) << "a fit on one side only";
      if (a.b.size() == b.b.size()) {
        EXPECT_EQ(a.b, b.b);
      }
      EXPECT_TRUE(same_number(a.error, b.error)) << a.error << " against " << b.error;
      EXPECT_TRUE(same_number(a.review, b.review)) << a.review << " against " << b.review;
      EXPECT_TRUE(same_number(a.lost_threshold, b.lost_threshold)) << a.lost_threshold << " against " << b.lost_threshold;
    }
    // The projects too: the same frames, fits and σ.
    const Project p = load_project(part + ".json");
    EXPECT_EQ(p.sigma, whole_project.sigma);
    EXPECT_EQ(p.frames.size(), whole_project.frames.size());
    for (size_t i = 0; i < std::min(p.frames.size(), whole_project.frames.size()); ++i) {
      const ProjectFrame &a = p.frames[i], &b = whole_project.frames[i];
      SCOPED_TRACE("project frame " + std::to_string(b.frame));
      EXPECT_EQ(a.frame, b.frame);
      EXPECT_EQ(to_string(a.status), to_string(b.status));
      EXPECT_EQ(a.fit.pose.rx, b.fit.pose.rx);
      EXPECT_EQ(a.fit.pose.ry, b.fit.pose.ry);
      EXPECT_EQ(a.fit.pose.rz, b.fit.pose.rz);
      EXPECT_EQ(a.fit.pose.tx, b.fit.pose.tx);
      EXPECT_EQ(a.fit.pose.ty, b.fit.pose.ty);
      EXPECT_EQ(a.fit.pose.scale, b.fit.pose.scale);
      EXPECT_EQ(a.fit.au, b.fit.au);
      EXPECT_TRUE(same_number(a.error, b.error));
    }
  }
}

}  // namespace
}  // namespace candide
