// The shape predictor's disk cache (adapt/landmark_cascade_cache.h) on the real model file:
// what it gives back is the model file's cascade exactly, it is what a later read uses, and a
// cache that is damaged or belongs to another model file is passed over for the file itself.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "candide/adapt/landmark_cascade_cache.h"
#include "candide/adapt/landmark_cascade_file.h"
#include "candide/adapt/landmark_detector.h"
#include "test_support.h"

using namespace candide;

namespace {

// Every array the prediction reads, compared whole.
void expect_same_cascade(const LandmarkCascade& a, const LandmarkCascade& b) {
  ASSERT_EQ(a.parts(), b.parts());
  ASSERT_EQ(a.depth(), b.depth());
  EXPECT_EQ(a.initial_shape(), b.initial_shape());
  ASSERT_EQ(a.levels().size(), b.levels().size());
  for (size_t k = 0; k < a.levels().size(); ++k) {
    EXPECT_EQ(a.levels()[k].anchor, b.levels()[k].anchor) << k;
    EXPECT_EQ(a.levels()[k].dx, b.levels()[k].dx) << k;
    EXPECT_EQ(a.levels()[k].dy, b.levels()[k].dy) << k;
    EXPECT_EQ(a.levels()[k].tree_begin, b.levels()[k].tree_begin) << k;
    EXPECT_EQ(a.levels()[k].tree_count, b.levels()[k].tree_count) << k;
  }
  ASSERT_EQ(a.trees().size(), b.trees().size());
  for (size_t t = 0; t < a.trees().size(); ++t) {
    ASSERT_EQ(a.trees()[t].split_begin, b.trees()[t].split_begin) << t;
    ASSERT_EQ(a.trees()[t].leaf_begin, b.trees()[t].leaf_begin) << t;
  }
  ASSERT_EQ(a.splits().size(), b.splits().size());
  for (size_t s = 0; s < a.splits().size(); ++s) {
    ASSERT_EQ(a.splits()[s].first, b.splits()[s].first) << s;
    ASSERT_EQ(a.splits()[s].second, b.splits()[s].second) << s;
    ASSERT_EQ(a.splits()[s].threshold, b.splits()[s].threshold) << s;
  }
  ASSERT_EQ(a.leaf_floats(), b.leaf_floats());
  EXPECT_EQ(std::memcmp(a.leaf_values(), b.leaf_values(), a.leaf_floats() * sizeof(float)), 0);
}

// The cache directory pointed at a test's own, for the test's length.
class CacheHome {
 public:
  explicit CacheHome(const std::string& dir) {
    const char* was = std::getenv("XDG_CACHE_HOME");
    if (was) saved_ = was, had_ = true;
    ::setenv("XDG_CACHE_HOME", dir.c_str(), 1);
  }
  ~CacheHome() {
    if (had_)
      ::setenv("XDG_CACHE_HOME", saved_.c_str(), 1);
    else
      ::unsetenv("XDG_CACHE_HOME");
  }

 private:
  std::string saved_;
  bool had_ = false;
};

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// The cache's last float is the last leaf value: changing it keeps every index valid, so a
// read that uses the cache gives it back changed.
void bump_last_leaf(const std::string& cache) {
  std::string bytes = bytes_of(cache);
  float last;
  std::memcpy(&last, bytes.data() + bytes.size() - sizeof last, sizeof last);
  last += 1000.0f;
  std::memcpy(&bytes[bytes.size() - sizeof last], &last, sizeof last);
  write_bytes(cache, bytes);
}
float last_leaf(const LandmarkCascade& c) { return c.leaf_values()[c.leaf_floats() - 1]; }

}  // namespace

TEST(LandmarkCascadeCache, GivesTheModelFilesCascadeAndIsWhatTheNextReadUses) {
  const CacheHome home(test::temp_dir("cascade_cache_home"));
  const std::string cache = landmark_cascade_cache_path(kShapePredictorFile);
  ASSERT_FALSE(cache.empty());
  std::filesystem::remove(cache);
  std::string why;
  const auto read = read_landmark_cascade(kShapePredictorFile, &why);
  ASSERT_TRUE(read.has_value()) << why;
  const auto first = cached_landmark_cascade(kShapePredictorFile, &why);  // reads the file, writes the cache
  ASSERT_TRUE(first.has_value()) << why;
  ASSERT_TRUE(std::filesystem::is_regular_file(cache));
  expect_same_cascade(*first, *read);
  const auto again = cached_landmark_cascade(kShapePredictorFile, &why);  // from the cache
  ASSERT_TRUE(again.has_value()) << why;
  expect_same_cascade(*again, *read);
  bump_last_leaf(cache);
  const auto bumped = cached_landmark_cascade(kShapePredictorFile, &why);
  ASSERT_TRUE(bumped.has_value());
  EXPECT_EQ(last_leaf(*bumped), last_leaf(*read) + 1000.0f) << "the second read did not use the cache";
}

TEST(LandmarkCascadeCache, PassesOverADamagedOrStaleCacheForTheModelFile) {
  const std::string dir = test::temp_dir("cascade_cache_damaged");
  const CacheHome home(dir);
  // A model file of its own, so that changing it leaves the real one alone.
  const std::string model = dir + "/predictor.dat";
  std::filesystem::copy_file(kShapePredictorFile, model, std::filesystem::copy_options::overwrite_existing);
  const std::string cache = landmark_cascade_cache_path(model);
  std::string why;
  const auto read = read_landmark_cascade(model, &why);
  ASSERT_TRUE(read.has_value()) << why;
  ASSERT_TRUE(cached_landmark_cascade(model, &why).has_value());
  const std::string good = bytes_of(cache);
  ASSERT_GT(good.size(), 4096u);

  auto expect_file_read = [&](const std::string& what) {
    const auto got = cached_landmark_cascade(model, &why);
    ASSERT_TRUE(got.has_value()) << what;
    expect_same_cascade(*got, *read);
    EXPECT_EQ(bytes_of(cache), good) << what << ": the cache was not written again";
  };
  write_bytes(cache, good.substr(0, good.size() / 2));
  expect_file_read("truncated");
  std::string bad_index = good;
  const uint32_t huge = 0xFFFFFFF0u;  // the first level's first anchor, out of the shape's points
  const size_t first_anchor = 80 + 4 * (read->initial_shape().size() + 3 * read->levels().size());
  std::memcpy(&bad_index[first_anchor], &huge, sizeof huge);
  write_bytes(cache, bad_index);
  expect_file_read("an anchor out of range");
  write_bytes(cache, "");
  expect_file_read("empty");

  // The model file changed since (here only its time: a new version would change its bytes
  // too): the stale cache, whose last leaf is bumped, is not used.
  bump_last_leaf(cache);
  std::filesystem::last_write_time(model, std::filesystem::last_write_time(model) + std::chrono::seconds(5));
  const auto fresh = cached_landmark_cascade(model, &why);
  ASSERT_TRUE(fresh.has_value());
  EXPECT_EQ(last_leaf(*fresh), last_leaf(*read));
}

TEST(LandmarkCascadeCache, SaysWhyAMissingModelCannotBeRead) {
  const std::string dir = test::temp_dir("cascade_cache_missing");
  const CacheHome home(dir);
  std::string why;
  EXPECT_FALSE(cached_landmark_cascade(dir + "/missing.dat", &why).has_value());
  EXPECT_NE(why.find("cannot be opened"), std::string::npos) << why;
}
