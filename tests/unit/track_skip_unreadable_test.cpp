// `candide track --skip-unreadable` on a real image folder made from a franck still: a
// damaged .jpg, a .jpg that is not an image and an image of another size inside the media
// become lost frames whose source says why, and the track goes on past each, both while it
// propagates and while it re-detects after a lost frame. Without the option the first bad
// frame is an error naming its file and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/io/frame_table.h"
#include "candide/io/project_file.h"
#include "test_support.h"

using namespace candide;
namespace fs = std::filesystem;

namespace {

const std::string kStill = std::string(CANDIDE_ASSETS_DIR) + "/media/franck_04035.jpg";

// frame_0000 … frame_0008: the still (a face that does not move), except
//   2: the still cut off after 9000 bytes (a truncated JPEG),
//   4: the still at half size (360×288 among 720×576),
//   6: a black frame of the right size (no texture under the fit: lost, then re-detection),
//   7: 5000 bytes that are no image, named .jpg (met while re-detecting).
std::string make_folder(const std::string& dir) {
  const std::string frames = dir + "/frames";
  fs::create_directories(frames);
  const cv::Mat still = cv::imread(kStill);
  EXPECT_FALSE(still.empty()) << kStill;
  const std::string bytes = test::read_text(kStill);
  for (int f = 0; f < 9; ++f) {
    const std::string path = frames + "/frame_000" + std::to_string(f) + ".jpg";
    if (f == 2) {
      test::write_text(path, bytes.substr(0, 9000));
    } else if (f == 4) {
      cv::Mat half;
      cv::resize(still, half, cv::Size(still.cols / 2, still.rows / 2), 0, 0, cv::INTER_AREA);
      EXPECT_TRUE(cv::imwrite(path, half));
    } else if (f == 6) {
      EXPECT_TRUE(cv::imwrite(path, cv::Mat(still.size(), still.type(), cv::Scalar::all(0))));
    } else if (f == 7) {
      std::string junk(5000, '\0');
      for (size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 2654435761u) >> 13);
      test::write_text(path, junk);
    } else {
      fs::copy_file(kStill, path);
    }
  }
  return frames;
}

std::map<int, const FrameRecord*> by_frame(const FrameTable& t) {
  std::map<int, const FrameRecord*> m;
  for (const auto& r : t.rows) m[r.frame] = &r;
  return m;
}

}  // namespace

TEST(TrackSkipUnreadable, WithoutTheOptionTheFirstBadFrameIsAnErrorNamingIt) {
  const std::string dir = test::temp_dir("skip_unreadable_default");
  const std::string frames = make_folder(dir);
  const auto r = test::run_candide("track '" + frames + "' --detect -o '" + dir + "/t.csv'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("frame_0002.jpg', is truncated"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/t.csv"));
}

TEST(TrackSkipUnreadable, BadFramesBecomeLostWithTheirReasonAndTheTrackGoesOn) {
  const std::string dir = test::temp_dir("skip_unreadable_forward");
  const std::string frames = make_folder(dir);
  const auto r = test::run_candide("track '" + frames + "' --detect --skip-unreadable -o '" + dir + "/t.csv' --project '" +
                                   dir + "/p.json'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("3 could not be read and were skipped"), std::string::npos) << r.out;

  const FrameTable table = read_frame_table(dir + "/t.csv");
  const auto rows = by_frame(table);
  ASSERT_EQ(rows.size(), 9u) << "a row for every frame of the folder";
  // The bad frames: lost, no fit, the reason as the source.
  const std::map<int, RecordSource> reasons = {
      {2, RecordSource::unreadable}, {4, RecordSource::other_size}, {7, RecordSource::unreadable}};
  for (const auto& [f, reason] : reasons) {
    EXPECT_EQ(rows.at(f)->status, FrameStatus::lost) << f;
    EXPECT_EQ(rows.at(f)->source, reason) << f;
    EXPECT_EQ(rows.at(f)->b.size(), 0) << f;
  }
  // Past a bad frame met while propagating, the track propagates on from the last fit: the
  // face does not move, so frame 3 (after 2) and 5 (after 4) keep frame 1's pose.
  for (int f : {1, 3, 5}) {
    ASSERT_EQ(rows.at(f)->status, FrameStatus::propagated) << f;
    ASSERT_EQ(rows.at(f)->b.size(), rows.at(0)->b.size()) << f;
    EXPECT_NEAR(rows.at(f)->b[3], rows.at(1)->b[3], 1.0) << "tx of frame " << f;
    EXPECT_NEAR(rows.at(f)->b[4], rows.at(1)->b[4], 1.0) << "ty of frame " << f;
  }
  // The black frame is lost by the lost rule (with its fit); the bad frame 7 is met while
  // re-detecting and skipped, and the track restarts on frame 8.
  EXPECT_EQ(rows.at(6)->status, FrameStatus::lost);
  EXPECT_GT(rows.at(6)->b.size(), 0);
  EXPECT_EQ(rows.at(8)->status, FrameStatus::redetected);
  EXPECT_NEAR(rows.at(8)->b[3], rows.at(1)->b[3], 3.0) << "the restart finds the same face";

  // The project holds the fitted frames on both sides of each bad one, and the bad ones as
  // the CSV has them: lost, no fit, their reason as the source.
  std::map<int, const ProjectFrame*> in_project;
  const Project project = load_project(dir + "/p.json");
  for (const auto& f : project.frames) in_project[f.frame] = &f;
  for (int f : {0, 1, 3, 5, 8}) {
    ASSERT_TRUE(in_project.count(f)) << f;
    EXPECT_TRUE(in_project.at(f)->has_fit) << f;
  }
  for (const auto& [f, reason] : reasons) {
    ASSERT_TRUE(in_project.count(f)) << f;
    EXPECT_EQ(in_project.at(f)->status, FrameStatus::lost) << f;
    EXPECT_EQ(in_project.at(f)->source, reason) << f;
    EXPECT_FALSE(in_project.at(f)->has_fit) << f;
  }
}

TEST(TrackSkipUnreadable, BackwardSkipsTheSameFrames) {
  const std::string dir = test::temp_dir("skip_unreadable_backward");
  const std::string frames = make_folder(dir);
  const auto r = test::run_candide("track '" + frames + "' --detect --backward --skip-unreadable -o '" + dir + "/t.csv'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const FrameTable table = read_frame_table(dir + "/t.csv");
  const auto rows = by_frame(table);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows.at(7)->source, RecordSource::unreadable);
  EXPECT_EQ(rows.at(4)->source, RecordSource::other_size);
  EXPECT_EQ(rows.at(2)->source, RecordSource::unreadable);
  for (int f : {2, 4, 7}) EXPECT_EQ(rows.at(f)->status, FrameStatus::lost) << f;
  // Decoding backward reads blocks of frames; a bad frame in a block is that frame's alone,
  // so the frames beside it are still tracked, down to frame 0.
  for (int f : {1, 3}) EXPECT_GT(rows.at(f)->b.size(), 0) << f;
  EXPECT_GT(rows.at(0)->b.size(), 0);
}
