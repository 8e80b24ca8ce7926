#include "candide/adapt/landmark_cascade.h"

#include <dlib/image_processing/shape_predictor.h>
#include <stdexcept>

namespace candide {

namespace {

// How many trees ahead a leaf is fetched: enough misses in flight to cover memory's latency
// (a tree's sum is ~35 vector adds), few enough that the fetched leaves are still in L1/L2.
constexpr uint32_t kFetchAhead = 8;

// Asks for the cache lines of `count` floats at `p`.
void fetch(const float* p, int count) {
  const char* end = reinterpret_cast<const char*>(p + count);
  for (const char* c = reinterpret_cast<const char*>(p); c < end; c += 64) __builtin_prefetch(c);
  __builtin_prefetch(end - 1);
}

}  // namespace

LandmarkCascade::LandmarkCascade(int parts, std::vector<float> initial_shape, std::vector<Level> levels,
                                 std::vector<Tree> trees, std::vector<Split> splits, int depth,
                                 std::shared_ptr<const float> leaf_values, uint64_t leaf_floats)
    : parts_(parts), depth_(depth), initial_(std::move(initial_shape)), levels_(std::move(levels)),
      trees_(std::move(trees)), splits_(std::move(splits)), leaves_(std::move(leaf_values)), leaf_floats_(leaf_floats) {
  // The reader checked every index against these sizes; a cascade made otherwise is a bug.
  if (parts_ < 1 || initial_.size() != size_t(2 * parts_) || depth_ < 1 || !leaves_)
    throw std::invalid_argument("LandmarkCascade: inconsistent sizes");
}

Eigen::Matrix2Xd LandmarkCascade::predict(const cv::Mat& grey, const cv::Rect& box) const {
  CV_Assert(grey.type() == CV_8UC1);
  // dlib's own helpers and types for every transform, so that each product and sum is the
  // one dlib::shape_predictor computes (its points are then the same, to the pixel).
  const int n = 2 * parts_;
  dlib::matrix<float, 0, 1> initial(n), shape(n);
  for (int j = 0; j < n; ++j) initial(j) = shape(j) = initial_[j];
  const dlib::rectangle rect(box.x, box.y, box.x + box.width - 1, box.y + box.height - 1);
  const dlib::point_transform_affine to_image = dlib::impl::unnormalizing_tform(rect);
  const int splits_per_tree = (1 << depth_) - 1;
  std::vector<float> feature;
  std::vector<const float*> leaf;
  for (const Level& level : levels_) {
    // The feature pixels: each anchor's place in the current shape plus its offset, turned
    // by the similarity that takes the initial shape to the current one, in the frame's pixels.
    const dlib::matrix<float, 2, 2> turn =
        dlib::matrix_cast<float>(dlib::impl::find_tform_between_shapes(initial, shape).get_m());
    feature.resize(level.anchor.size());
    for (size_t i = 0; i < feature.size(); ++i) {
      const dlib::vector<float, 2> offset(level.dx[i], level.dy[i]);
      const dlib::point p = to_image(turn * offset + dlib::impl::location(shape, level.anchor[i]));
      const bool inside = p.x() >= 0 && p.y() >= 0 && p.x() < grey.cols && p.y() < grey.rows;
      feature[i] = inside ? float(grey.ptr<uint8_t>(int(p.y()))[p.x()]) : 0.0f;
    }
    // Every tree of the level adds the leaf its comparisons lead to. The comparisons read
    // only this level's feature pixels, so all trees are walked first and their leaves then
    // summed, each fetched from memory a few trees ahead: the 4 MB of leaf values a
    // prediction reads (7 500 leaves of 544 bytes, out of 65 MB) are mostly cache misses, and
    // walking and summing tree by tree waited for each in turn. Each coordinate still gets its
    // leaves added in the trees' order, as dlib adds them, so the sums are dlib's to the bit.
    leaf.resize(level.tree_count);
    for (uint32_t i = 0; i < level.tree_count; ++i) {
      const Tree& tree = trees_[level.tree_begin + i];
      const Split* split = splits_.data() + tree.split_begin;
      int node = 0;
      while (node < splits_per_tree) {
        const Split& at = split[node];
        node = 2 * node + 2 - int(feature[at.first] - feature[at.second] > at.threshold);
      }
      leaf[i] = leaves_.get() + tree.leaf_begin + uint64_t(node - splits_per_tree) * n;
    }
    Eigen::Map<Eigen::ArrayXf> sum(shape.begin(), n);
    for (uint32_t i = 0; i < level.tree_count; ++i) {
      if (i + kFetchAhead < level.tree_count) fetch(leaf[i + kFetchAhead], n);
      sum += Eigen::Map<const Eigen::ArrayXf>(leaf[i], n);
    }
  }
  Eigen::Matrix2Xd points(2, parts_);
  for (int k = 0; k < parts_; ++k) {
    const dlib::point p = to_image(dlib::impl::location(shape, k));
    points(0, k) = double(p.x());
    points(1, k) = double(p.y());
  }
  return points;
}

}  // namespace candide
