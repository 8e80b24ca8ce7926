// The landmark detector's own reading of dlib's models (adapt/landmark_cascade_file.h,
// adapt/hog_face_detector_data.h) against dlib's: the same model, to the bit, and the same
// points, on the real model file from libdlib-data and real frames of franck.mp4.
#include <gtest/gtest.h>

#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_processing/shape_predictor.h>
#include <dlib/opencv/cv_image.h>
#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "candide/adapt/hog_face_detector_data.h"
#include "candide/adapt/landmark_cascade_file.h"
#include "candide/adapt/landmark_detector.h"
#include "candide/track/frame_source.h"
#include "test_support.h"

using namespace candide;

namespace {

std::string model_file() { return kShapePredictorFile; }

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// dlib's serialisation of the cascade's parts, from dlib's own types: its head (the version,
// the initial shape and the number of levels), the forest of level `level`, and its tail (the
// anchors and offsets of every level).
struct DlibBytes {
  std::string head, tail;
  std::vector<std::string> forests;
};
DlibBytes serialised_by_dlib(const LandmarkCascade& c, int levels_written) {
  const int n = 2 * c.parts(), leaves = 1 << c.depth();
  DlibBytes out;
  std::ostringstream head, tail;
  dlib::matrix<float, 0, 1> initial(n);
  for (int j = 0; j < n; ++j) initial(j) = c.initial_shape()[j];
  dlib::serialize(int(1), head);
  dlib::serialize(initial, head);
  dlib::serialize(static_cast<unsigned long>(c.levels().size()), head);
  out.head = head.str();
  std::vector<std::vector<unsigned long>> anchors;
  std::vector<std::vector<dlib::vector<float, 2>>> deltas;
  for (int k = 0; k < int(c.levels().size()); ++k) {
    const LandmarkCascade::Level& level = c.levels()[k];
    anchors.emplace_back(level.anchor.begin(), level.anchor.end());
    deltas.emplace_back();
    for (size_t i = 0; i < level.dx.size(); ++i) deltas.back().emplace_back(level.dx[i], level.dy[i]);
    if (k >= levels_written) continue;
    std::vector<dlib::impl::regression_tree> forest;
    for (uint32_t t = level.tree_begin; t < level.tree_begin + level.tree_count; ++t) {
      dlib::impl::regression_tree tree;
      for (int s = 0; s < leaves - 1; ++s) {
        const LandmarkCascade::Split& split = c.splits()[c.trees()[t].split_begin + s];
        tree.splits.push_back({split.first, split.second, split.threshold});
      }
      for (int l = 0; l < leaves; ++l) {
        dlib::matrix<float, 0, 1> leaf(n);
        for (int j = 0; j < n; ++j) leaf(j) = c.leaf_values()[c.trees()[t].leaf_begin + uint64_t(l) * n + j];
        tree.leaf_values.push_back(leaf);
      }
      forest.push_back(std::move(tree));
    }
    std::ostringstream bytes;
    dlib::serialize(forest, bytes);
    out.forests.push_back(bytes.str());
  }
  dlib::serialize(anchors, tail);
  dlib::serialize(deltas, tail);
  out.tail = tail.str();
  return out;
}

cv::Mat franck_grey(int f) {
  cv::Mat bgr, grey;
  open_frame_source(std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4")->read(f, bgr);
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

}  // namespace

TEST(LandmarkCascade, ReadsTheModelFileToTheBitAsDlibWritesIt) {
  std::string why;
  const auto cascade = read_landmark_cascade(model_file(), &why);
  ASSERT_TRUE(cascade.has_value()) << why;
  EXPECT_EQ(cascade->parts(), 68);
  ASSERT_GE(cascade->levels().size(), 2u);
  // dlib writing back what was read gives the file itself: its head, the first two levels'
  // trees (two million floats, through both of the reader's paths) and its tail. (All fifteen
  // levels take dlib several seconds to write; the others are read by the same code.)
  const DlibBytes again = serialised_by_dlib(*cascade, 2);
  const std::string file = file_bytes(model_file());
  size_t at = 0;
  EXPECT_TRUE(file.compare(at, again.head.size(), again.head) == 0) << "head";
  at += again.head.size();
  for (size_t k = 0; k < again.forests.size(); ++k) {
    EXPECT_TRUE(file.compare(at, again.forests[k].size(), again.forests[k]) == 0) << "level " << k;
    at += again.forests[k].size();
  }
  ASSERT_GT(file.size(), at + again.tail.size());
  EXPECT_TRUE(file.compare(file.size() - again.tail.size(), again.tail.size(), again.tail) == 0) << "tail";
}

TEST(LandmarkCascade, PlacesDlibsPointsInAnyBox) {
  dlib::shape_predictor dlibs;
  dlib::deserialize(model_file()) >> dlibs;
  const auto cascade = read_landmark_cascade(model_file(), nullptr);
  ASSERT_TRUE(cascade.has_value());
  for (int f : {0, 1200, 3000}) {
    const cv::Mat grey = franck_grey(f);
    // The face's box and boxes moved, grown, shrunk and half outside the frame.
    for (const cv::Rect box : {cv::Rect(130, 80, 130, 130), cv::Rect(145, 70, 130, 130), cv::Rect(110, 60, 170, 170),
                               cv::Rect(150, 100, 90, 90), cv::Rect(-60, 150, 160, 160)}) {
      const dlib::full_object_detection d = dlibs(dlib::cv_image<unsigned char>(grey),
                                                  dlib::rectangle(box.x, box.y, box.x + box.width - 1, box.y + box.height - 1));
      const Eigen::Matrix2Xd ours = cascade->predict(grey, box);
      for (int k = 0; k < 68; ++k) {
        EXPECT_EQ(ours(0, k), d.part(k).x()) << "frame " << f << " box " << box << " point " << k;
        EXPECT_EQ(ours(1, k), d.part(k).y()) << "frame " << f << " box " << box << " point " << k;
      }
    }
  }
}

TEST(LandmarkCascade, SaysWhyADamagedFileCannotBeRead) {
  const std::string file = file_bytes(model_file());
  const std::string dir = test::temp_dir("landmark_cascade");
  auto why_of = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
    std::string why;
    EXPECT_FALSE(read_landmark_cascade(dir + "/" + name, &why).has_value()) << name;
    return why;
  };
  EXPECT_NE(why_of("cut.dat", file.substr(0, 10 << 20)).find("truncated"), std::string::npos);
  std::string version = file.substr(0, 1 << 20);
  version[1] = 2;  // the version's one byte
  EXPECT_NE(why_of("version.dat", version).find("version"), std::string::npos);
  EXPECT_NE(why_of("empty.dat", "").find("empty"), std::string::npos);
  std::string why;
  EXPECT_FALSE(read_landmark_cascade(dir + "/missing.dat", &why).has_value());
  EXPECT_NE(why.find("cannot be opened"), std::string::npos) << why;
}

TEST(HogFaceDetector, IsTheOneDlibShipsCompressed) {
  const std::string built(reinterpret_cast<const char*>(kHogFaceDetector), kHogFaceDetectorSize);
  EXPECT_TRUE(built == dlib::get_serialized_frontal_faces());
}
