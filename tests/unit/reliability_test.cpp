// The reliability rules that need more than one command and a folder: a second process on
// one project, symbolic links, devices, a full disk, files from Windows editors, and the
// fits a run hands to the next. The one-command cases live in broken_inputs_test.cpp.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <set>
#include <sstream>
#include <algorithm>
#include <cerrno>
#include <cstring>

#include "candide/io/frame_table.h"
#include "candide/io/project_file.h"
#include "candide/io/project_lock.h"
#include "candide/io/pts_file.h"
#include "candide/io/wfm_reader.h"
#include "test_support.h"

using namespace candide;
namespace fs = std::filesystem;

namespace {

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }
const std::string kVideo = media("franck.mp4");
const std::string kStill = media("franck_01829.jpg");
const char* const kFit =
    R"({"rotation_deg": [0, 0, 0], "translation_px": [198, 139], "scale": 115.6, "au": {"Jaw drop": 0.1}, "su": {}})";

std::string q(const std::string& s) { return "'" + s + "'"; }

// One sentence on one line, starting "candide: " and holding `fragment`.
void expect_one_sentence(const test::CommandResult& r, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("candide: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
}

// ---- one writer per project

TEST(ProjectLock, ASecondWriterIsRefusedAndTheProjectKept) {
  const std::string dir = test::temp_dir("lock_second_writer");
  const std::string project = dir + "/p.json";
  auto r = test::run_candide("track " + q(kVideo) + " --detect --frames 0:3 --project " + q(project));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string saved = test::read_text(project);
  {
    // This process is the first writer (as a running track or the GUI saving would be).
    const ProjectLock held(project);
    r = test::run_candide("track " + q(kVideo) + " --detect --frames 3:6 --project " + q(project));
    expect_one_sentence(r, "is being written by another run");
    EXPECT_EQ(test::read_text(project), saved) << "the refused writer changed the project";
  }
  EXPECT_FALSE(fs::exists(ProjectLock::lock_path(project))) << "the lock file stays behind";
  // Released: the next writer goes ahead, and both runs' frames are in the project.
  r = test::run_candide("track " + q(kVideo) + " --detect --frames 3:6 --project " + q(project));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project p = load_project(project);
  std::set<int> frames;
  for (const auto& f : p.frames) frames.insert(f.frame);
  EXPECT_EQ(frames, (std::set<int>{0, 1, 2, 3, 4, 5}));
}

TEST(ProjectLock, TheLockIsPerProjectAndReleasedOnDestruction) {
  const std::string dir = test::temp_dir("lock_per_project");
  {
    const ProjectLock a(dir + "/a.json");
    const ProjectLock b(dir + "/b.json");  // another project beside it: no conflict
    test::expect_input_error([&] { ProjectLock again(dir + "/a.json"); }, dir + "/a.json", "another run");
  }
  const ProjectLock a(dir + "/a.json");  // released, so it can be taken again
  SUCCEED();
}

// ---- the person's start fit stays in the project

TEST(TrackProject, InitFitIsKeptAsFrameZero) {
  const std::string dir = test::temp_dir("init_keeps_frame0");
  test::write_text(dir + "/f.json", kFit);
  const auto r = test::run_candide("track " + q(kVideo) + " --init " + q(dir + "/f.json") + " --frames 0:4 -o " +
                                   q(dir + "/o.csv") + " --project " + q(dir + "/p.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Project p = load_project(dir + "/p.json");
  ASSERT_FALSE(p.frames.empty());
  EXPECT_EQ(p.frames[0].frame, 0);
  EXPECT_EQ(p.frames[0].status, FrameStatus::key);
  EXPECT_EQ(p.frames[0].source, RecordSource::person);
  EXPECT_NEAR(p.frames[0].fit.pose.tx, 198, 1e-9);
  EXPECT_NEAR(p.frames[0].fit.pose.scale, 115.6, 1e-9);
  EXPECT_EQ(p.frames.size(), 4u);
  const FrameTable t = read_frame_table(dir + "/o.csv");
  EXPECT_EQ(t.rows[0].source, RecordSource::person);  // the CSV and the project agree
}

// ---- symbolic links and devices as outputs

TEST(OutputTargets, ASymlinkedProjectIsWrittenThroughItsLink) {
  const std::string dir = test::temp_dir("symlinked_project");
  fs::create_directories(dir + "/real");
  fs::create_symlink("real/p.json", dir + "/p.json");
  auto r = test::run_candide("track " + q(kVideo) + " --detect --frames 0:3 --project " + q(dir + "/p.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide("track " + q(kVideo) + " --detect --frames 3:5 --project " + q(dir + "/p.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir + "/p.json")) << "the link was replaced by a file";
  const Project p = load_project(dir + "/real/p.json");
  EXPECT_EQ(p.frames.size(), 5u) << "the file the link names is stale";
  EXPECT_TRUE(fs::exists(dir + "/real/p.json.bak"));  // the backup sits beside the real file
}

TEST(OutputTargets, ASymlinkedVideoOutputGetsTheNewVideo) {
  const std::string dir = test::temp_dir("symlinked_video");
  test::write_text(dir + "/old.mp4", "an earlier render");
  fs::create_symlink("old.mp4", dir + "/l.mp4");
  auto r = test::run_candide("track " + q(kVideo) + " --detect --frames 0:3 -o " + q(dir + "/f.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide("render " + q(kVideo) + " --fits " + q(dir + "/f.csv") + " --frames 0:3 -o " + q(dir + "/l.mp4"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir + "/l.mp4"));
  cv::VideoCapture v(dir + "/old.mp4", cv::CAP_FFMPEG);
  ASSERT_TRUE(v.isOpened());
  EXPECT_EQ(v.get(cv::CAP_PROP_FRAME_COUNT), 3);
}

TEST(OutputTargets, ADeviceIsWrittenInPlaceNeverReplaced) {
  struct stat before {};
  ASSERT_EQ(::stat("/dev/null", &before), 0);
  const auto r = test::run_candide("fit " + q(kStill) + " --detect -o /dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  struct stat after {};
  ASSERT_EQ(::stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode)) << "/dev/null is no longer a device";
  EXPECT_EQ(after.st_rdev, before.st_rdev);
}

// ---- a full disk: every write checked, the previous output kept

class FullDisk : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("full_disk");
    disk_ = dir_ + "/disk";
    fs::create_directories(disk_);
    if (::geteuid() != 0) GTEST_SKIP() << "skipped: mounting a small tmpfs needs root, and this runs as uid " << ::geteuid();
    if (::mount("tmpfs", disk_.c_str(), "tmpfs", 0, "size=256k") != 0)
      GTEST_SKIP() << "skipped: cannot mount a tmpfs at " << disk_ << ": " << std::strerror(errno);
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(disk_.c_str(), MNT_DETACH);
  }
  std::string dir_, disk_;
  bool mounted_ = false;
};

TEST_F(FullDisk, RenderFailsInOneSentenceAndKeepsThePreviousVideo) {
  auto r = test::run_candide("track " + q(kVideo) + " --detect --frames 0:2 -o " + q(dir_ + "/f.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::write_text(disk_ + "/v.mp4", "the previous good video");
  // 200 frames of 360×288 are several MB: far past the 256 kB of the disk.
  r = test::run_candide("render " + q(kVideo) + " --fits " + q(dir_ + "/f.csv") + " --frames 0:200 -o " +
                        q(disk_ + "/v.mp4"));
  expect_one_sentence(r, "v.mp4");
  EXPECT_EQ(r.out.find("rendered"), std::string::npos) << "it reported success: " << r.out;
  EXPECT_EQ(test::read_text(disk_ + "/v.mp4"), "the previous good video");
  EXPECT_EQ(std::distance(fs::directory_iterator(disk_), fs::directory_iterator()), 1) << "a staged file stays behind";
}

TEST_F(FullDisk, CompareDiffOntoAFullDiskSaysSo) {
  cv::Mat a(800, 800, CV_8UC3), b(800, 800, CV_8UC3);
  cv::randu(a, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::randu(b, cv::Scalar::all(0), cv::Scalar::all(255));
  ASSERT_TRUE(cv::imwrite(dir_ + "/a.png", a));
  ASSERT_TRUE(cv::imwrite(dir_ + "/b.png", b));
  // Noise does not compress: the difference PNG (800×800, grey or colour) is 640 kB or more,
  // past the disk's 256 kB.
  const auto r = test::run_candide("compare " + q(dir_ + "/a.png") + " " + q(dir_ + "/b.png") + " --tolerance 255 --diff " +
                                   q(disk_ + "/d.png"));
  expect_one_sentence(r, "d.png");
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(disk_)) << "a half-written difference image stays behind";
}

TEST_F(FullDisk, SynthFailsAndKeepsTheFinishedSequence) {
  const std::string seq = disk_ + "/seq";
  fs::create_directories(seq + "/frames");
  test::write_text(seq + "/synth.json", "{\"a finished\": \"sequence\"}\n");
  test::write_text(seq + "/frames/000000.png", "frame 0");
  test::write_text(dir_ + "/f.json", kFit);
  const auto r = test::run_candide("synth --image " + q(kStill) + " --fit " + q(dir_ + "/f.json") + " --frames 40 -o " +
                                   q(seq) + " --renderer cpu");
  expect_one_sentence(r, "No space left on device");
  EXPECT_EQ(test::read_text(seq + "/synth.json"), "{\"a finished\": \"sequence\"}\n");
  EXPECT_EQ(test::read_text(seq + "/frames/000000.png"), "frame 0");
  EXPECT_EQ(std::distance(fs::directory_iterator(disk_), fs::directory_iterator()), 1) << "a staged folder stays behind";
}

// ---- files from Windows editors: a UTF-8 byte-order mark is accepted

TEST(ByteOrderMark, ModelFileWithAMarkReadsLikeWithout) {
  const std::string dir = test::temp_dir("bom_wfm");
  test::write_text(dir + "/m.wfm", "\xEF\xBB\xBF" + test::read_text(test::model_path()));
  const Model with = read_model_file(dir + "/m.wfm");
  EXPECT_EQ(with.vertex_count(), test::real_model().vertex_count());
  EXPECT_EQ(with.mean, test::real_model().mean);
  EXPECT_EQ(with.animation_units.size(), test::real_model().animation_units.size());
}

TEST(ByteOrderMark, PtsFileWithAMarkReadsLikeWithout) {
  const std::string dir = test::temp_dir("bom_pts");
  Eigen::Matrix2Xd points(2, 3);
  points << 10.5, 20, 30, 40, 50.25, 60;
  write_pts(dir + "/plain.pts", points);
  test::write_text(dir + "/marked.pts", "\xEF\xBB\xBF" + test::read_text(dir + "/plain.pts"));
  EXPECT_EQ(read_pts(dir + "/marked.pts"), read_pts(dir + "/plain.pts"));
}

// ---- CSV animation-unit columns are matched by name, not position

TEST(UnitsByName, ACsvWithItsUnitColumnsReorderedTrainsModelsTheTrackAccepts) {
  const std::string dir = test::temp_dir("units_by_name");
  auto r = test::run_candide("track " + q(kVideo) + " --detect --frames 0:12 -o " + q(dir + "/f.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Swap the AUV11 and AUV5 columns, header and values, as another tool might order them.
  std::ifstream in(dir + "/f.csv");
  std::ofstream out(dir + "/swapped.csv");
  int a = -1, b = -1;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (a < 0) {
      a = int(std::find(cells.begin(), cells.end(), "AUV11") - cells.begin());
      b = int(std::find(cells.begin(), cells.end(), "AUV5") - cells.begin());
      ASSERT_LT(a, int(cells.size()));
      ASSERT_LT(b, int(cells.size()));
    }
    std::swap(cells[a], cells[b]);
    for (size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << "\n";
  }
  out.close();
  const FrameTable swapped = read_frame_table(dir + "/swapped.csv");
  ASSERT_EQ(swapped.au_codes.front(), "AUV5");
  r = test::run_candide("train --media " + q(kVideo) + " --fits " + q(dir + "/swapped.csv") +
                        " --status adapted,propagated -o " + q(dir + "/models"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_candide("track " + q(kVideo) + " --detect --method aam --model-dir " + q(dir + "/models") +
                        " --frames 0:3 -o " + q(dir + "/aam.csv"));
  EXPECT_EQ(r.exit_code, 0) << "the same six units in another order were refused: " << r.err;
}

}  // namespace
