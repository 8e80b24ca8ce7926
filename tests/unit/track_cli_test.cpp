// `candide track`, `train` and `fit` as a user runs them, on the real sample video.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/videoio.hpp>

#include "candide/adapt/face_detector.h"
#include "candide/io/frame_table.h"
#include "candide/io/pts_file.h"
#include "test_support.h"

using namespace candide;

namespace {
std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }
}  // namespace

TEST(TrackCli, Franck500FramesFromDetection) {
  const std::string dir = test::temp_dir("track_franck");
  auto r = test::run_candide("track '" + media("franck.mp4") +
                             "' --detect --method exhaustive --error previous --frames 0:500 -o " + dir + "/fits.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ms per frame"), std::string::npos) << r.out;
  FrameTable t = read_frame_table(dir + "/fits.csv");
  ASSERT_EQ(t.rows.size(), 500u);
  EXPECT_EQ(t.rows[0].source, RecordSource::dlib68);
  int tracked = 0;
  for (const auto& row : t.rows) tracked += row.status == FrameStatus::propagated;
  EXPECT_EQ(tracked, 499) << r.out;
  EXPECT_EQ(t.au_codes, (std::vector<std::string>{"AUV11", "AUV2", "AUV14", "AUV0", "AUV3", "AUV5"}));
  // The reference: OpenCV's own Haar cascade, run here on every 25th frame decoded here,
  // independent of the track (which detects only at frame 0). The mesh centre must stay on
  // the detected face: within a fifth of the box width across, inside the box down.
  cv::CascadeClassifier cascade(std::string(kCascadeDir) + "/haarcascade_frontalface_default.xml");
  ASSERT_FALSE(cascade.empty());
  cv::VideoCapture video(media("franck.mp4"), cv::CAP_FFMPEG);
  ASSERT_TRUE(video.isOpened());
  cv::Mat frame, gray;
  int checked = 0;
  for (int f = 0; f < 500 && video.read(frame); ++f) {
    if (f % 25 != 0) continue;
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::Rect> faces;
    cascade.detectMultiScale(gray, faces, 1.1, 5, 0, cv::Size(60, 60));
    if (faces.size() != 1) continue;  // no face or an ambiguous one: no reference here
    const cv::Rect box = faces[0];
    const Eigen::Vector2d c = t.vertices[f].rowwise().mean();
    const double width = t.vertices[f].row(0).maxCoeff() - t.vertices[f].row(0).minCoeff();
    EXPECT_LT(std::abs(c.x() - (box.x + box.width / 2.0)), 0.2 * box.width) << "frame " << f;
    EXPECT_GT(c.y(), box.y) << "frame " << f;
    EXPECT_LT(c.y(), box.y + box.height) << "frame " << f;
    EXPECT_GT(width, 0.6 * box.width) << "frame " << f;
    EXPECT_LT(width, 1.6 * box.width) << "frame " << f;
    ++checked;
  }
  EXPECT_GE(checked, 15) << "the reference found a single face on too few of the 20 frames checked";
}

TEST(TrackCli, TrainThenTrackWithTheAam) {
  const std::string dir = test::temp_dir("train_aam");
  auto r = test::run_candide("track '" + media("franck.mp4") + "' --detect --frames 0:40 -o " + dir + "/fits.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide("train --media '" + media("franck.mp4") + "' --fits " + dir + "/fits.csv --status adapted,propagated -o " +
                        dir + "/models");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trained on 40 frames"), std::string::npos) << r.out;
  r = test::run_candide("track '" + media("franck.mp4") + "' --detect --method aam --model-dir " + dir +
                        "/models --frames 0:40 -o " + dir + "/aam.csv --pts-dir " + dir + "/pts");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  FrameTable t = read_frame_table(dir + "/aam.csv");
  EXPECT_EQ(t.rows.size(), 40u);
  EXPECT_EQ(t.rows[5].source, RecordSource::aam);
  EXPECT_EQ(read_pts(dir + "/pts/frame_000005.pts").cols(), 113);
}

// train --status takes the words export --status takes, through the same rule
// (export/frame_choice.h): "unflagged" leaves out the rows the review check flagged. A
// 4-frame track whose frame 2 is then marked as flagged (review 0.5, over the 0.08 flag).
TEST(TrackCli, TrainLeavesOutTheFlaggedRows) {
  const std::string dir = test::temp_dir("train_unflagged");
  auto r = test::run_candide("track '" + media("franck.mp4") + "' --detect --frames 0:4 -o " + dir + "/fits.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream in(test::read_text(dir + "/fits.csv")), out;
  int review_column = -1;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (review_column < 0) review_column = int(std::find(cells.begin(), cells.end(), "review") - cells.begin());
    else if (cells[0] == "2") cells[size_t(review_column)] = "0.5";
    for (size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << "\n";
  }
  test::write_text(dir + "/flagged.csv", out.str());
  const std::string train = "train --media '" + media("franck.mp4") + "' --fits " + dir + "/flagged.csv -o " + dir;
  r = test::run_candide(train + "/all --status adapted,propagated");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trained on 4 frames"), std::string::npos) << r.out;
  r = test::run_candide(train + "/unflagged --status adapted,propagated,unflagged");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trained on 3 frames"), std::string::npos) << r.out;
  r = test::run_candide(train + "/loose --status adapted,propagated,unflagged --review-flag 0.6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trained on 4 frames"), std::string::npos) << "0.5 is under a 0.6 flag: " << r.out;
}

TEST(TrackCli, BadInputIsOneSentenceAndNonZero) {
  const std::string dir = test::temp_dir("track_bad");
  test::write_text(dir + "/junk.mp4", "this is not a video at all");
  std::string pts67 = "version: 1\nn_points: 67\n{\n";
  for (int i = 0; i < 67; ++i) pts67 += "10 20\n";
  pts67 += "}\n";
  test::write_text(dir + "/p67.pts", pts67);
  const std::string franck = "'" + media("franck.mp4") + "'";
  struct Case { std::string args, expect; };
  const Case cases[] = {
      {"track /no/such/video.mp4 --detect -o " + dir + "/a.csv", "/no/such/video.mp4"},
      {"track " + dir + "/junk.mp4 --detect -o " + dir + "/a.csv", "junk.mp4"},
      {"track " + franck + " --init-landmarks " + dir + "/p67.pts -o " + dir + "/a.csv", "67 points"},
      {"track " + franck + " --detect --frames 10:5 -o " + dir + "/a.csv", "10:5"},
      {"track " + franck + " --detect --frames 9000:9010 -o " + dir + "/a.csv", "4800 frames"},
      {"track " + franck + " --init /no/fit.json -o " + dir + "/a.csv", "/no/fit.json"},
      {"track " + franck + " --detect --method aam --model-dir /no/models -o " + dir + "/a.csv", "/no/models"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    auto r = test::run_candide(c.args);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_LT(r.exit_code, 100) << "crashed: " << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
}

TEST(TrackCli, FitOneStillWithOverlay) {
  const std::string dir = test::temp_dir("fit_still");
  auto r = test::run_candide("fit '" + media("franck_01829.jpg") + "' -o " + dir + "/fit.json --overlay " + dir + "/o.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string json = test::read_text(dir + "/fit.json");
  EXPECT_NE(json.find("rotation_deg"), std::string::npos);
  EXPECT_NE(json.find("Jaw drop"), std::string::npos);
  EXPECT_GT(test::read_text(dir + "/o.png").size(), 1000u);
}

TEST(TrackCli, DecoupledWithItsSettings) {
  const std::string dir = test::temp_dir("track_decoupled");
  auto r = test::run_candide("track '" + media("franck.mp4") + "' --detect --method decoupled --features 60 " +
                             "--ransac-iterations 100 --ransac-threshold 1.5 --frames 0:30 -o " + dir + "/d.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  FrameTable t = read_frame_table(dir + "/d.csv");
  ASSERT_EQ(t.rows.size(), 30u);
  EXPECT_EQ(t.rows[10].source, RecordSource::decoupled);
  EXPECT_EQ(t.rows[29].status, FrameStatus::propagated);
  // A setting out of range is refused before any work.
  r = test::run_candide("track '" + media("franck.mp4") + "' --detect --method decoupled --features 1 -o " + dir + "/x.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--features"), std::string::npos) << r.err;
}

TEST(TrackCli, SearchPaperIsSection51AsWritten) {
  // §5.1 as written: n = dim·N·T (+ n_refi) per frame, N = 11, dim = 12. The default's
  // counts (N = 7 and the finer levels) do not have that form on franck's frames.
  const std::string dir = test::temp_dir("track_search");
  const long per_step = 12 * 11, refinement = 10;
  std::map<std::string, int> fits;
  for (const std::string search : {"paper", "default"}) {
    auto r = test::run_candide("track '" + media("franck.mp4") + "' --detect --method exhaustive --search " + search +
                               " --frames 0:8 -o " + dir + "/" + search + ".csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const FrameTable t = read_frame_table(dir + "/" + search + ".csv");
    ASSERT_EQ(t.rows.size(), 8u);
    for (size_t i = 1; i < t.rows.size(); ++i) {
      const long rest = t.rows[i].evaluations % per_step;
      fits[search] += t.rows[i].evaluations >= per_step && (rest == 0 || rest == refinement);
    }
  }
  EXPECT_EQ(fits["paper"], 7);
  EXPECT_LT(fits["default"], 7);
  auto r = test::run_candide("track '" + media("franck.mp4") + "' --detect --search fastest -o " + dir + "/x.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--search"), std::string::npos) << r.err;
}
