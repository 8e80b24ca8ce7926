#pragma once
// dlib's 68-point shape predictor (Kazemi & Sullivan's cascade of regression trees) held in
// flat arrays: every tree's leaf vectors in one block of memory, so that reading the 95 MB
// model costs one allocation instead of dlib's 120 000 (on the machines this was measured on
// a page fault costs ~10 µs, and dlib's own reader spent 0.55 s of CPU, most of a track's
// start). The prediction is dlib's, computed with dlib's own transforms and in dlib's order,
// so its points are dlib::shape_predictor's exactly (tests: LandmarkCascade.*).
//
// Read by adapt/landmark_cascade_file.h; used by adapt/landmark_detector.h.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

namespace candide {

class LandmarkCascade {
 public:
  // A split node: the feature pixels it compares and the threshold of their difference.
  struct Split {
    uint32_t first, second;
    float threshold;
  };
  // A complete binary tree: `depth` levels of splits (2^depth − 1 of them, breadth first)
  // over 2^depth leaves, each leaf a vector of 2·parts floats (the shape's update).
  struct Tree {
    uint32_t split_begin;  // index into splits()
    uint64_t leaf_begin;   // float index of its first leaf into leaf_values()
  };
  // One level of the cascade: the feature pixels it reads, each the position of one shape
  // point (`anchor`) plus an offset (`dx`, `dy`) in the initial shape's frame, and its trees.
  struct Level {
    std::vector<uint32_t> anchor;
    std::vector<float> dx, dy;
    uint32_t tree_begin, tree_count;
  };

  // The parts of one shape (68 for iBUG), its initial (mean) shape in the unit box as
  // x0 y0 x1 y1 …, the levels in order, every tree's splits and leaves, and the leaf values'
  // storage (at least the size the trees index; see landmark_cascade_file.cpp).
  LandmarkCascade(int parts, std::vector<float> initial_shape, std::vector<Level> levels, std::vector<Tree> trees,
                  std::vector<Split> splits, int depth, std::shared_ptr<const float> leaf_values, uint64_t leaf_floats);

  int parts() const { return parts_; }
  int depth() const { return depth_; }
  const std::vector<float>& initial_shape() const { return initial_; }
  const std::vector<Level>& levels() const { return levels_; }
  const std::vector<Tree>& trees() const { return trees_; }
  const std::vector<Split>& splits() const { return splits_; }
  const float* leaf_values() const { return leaves_.get(); }
  uint64_t leaf_floats() const { return leaf_floats_; }

  // The 2×parts points (whole pixels, as dlib gives them) of the face in `box` of an 8-bit
  // grey, continuous image.
  Eigen::Matrix2Xd predict(const cv::Mat& grey, const cv::Rect& box) const;

 private:
  int parts_, depth_;
  std::vector<float> initial_;
  std::vector<Level> levels_;
  std::vector<Tree> trees_;
  std::vector<Split> splits_;
  std::shared_ptr<const float> leaves_;
  uint64_t leaf_floats_;
};

}  // namespace candide
