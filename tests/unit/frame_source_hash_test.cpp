// frame_source_hash: the fingerprint that catches a seek landing on another frame. It must
// see every byte (a hash of sampled rows or words would miss a change elsewhere), whatever
// the image's width, and not let changes cancel.
#include <gtest/gtest.h>

#include "candide/track/frame_source_hash.h"

using namespace candide;

namespace {

cv::Mat noise_frame(cv::Size size) {
  cv::Mat m(size, CV_8UC3);
  cv::RNG rng(26);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

}  // namespace

TEST(FrameSourceHash, EveryByteCounts) {
  // 2000 bytes a row: not a multiple of the 256-byte stride of the hash's parallel chains, so
  // the words that go through the tail are covered too.
  for (cv::Size size : {cv::Size(40, 30), cv::Size(667, 3)}) {
    const cv::Mat frame = noise_frame(size);
    const uint64_t h = frame_source_hash(frame);
    EXPECT_EQ(frame_source_hash(frame.clone()), h);
    cv::Mat changed = frame.clone();
    unsigned char* p = changed.ptr();
    for (size_t i = 0; i < changed.total() * changed.elemSize(); ++i) {
      p[i] ^= 1;
      ASSERT_NE(frame_source_hash(changed), h) << size << ", byte " << i;
      p[i] ^= 1;
    }
  }
}

TEST(FrameSourceHash, TopBitFlipsDoNotCancel) {
  // A plain FNV multiply leaves a flip of a word's top bit alone, so two such flips in one
  // chain would cancel; flips at every pair of words a chain's stride apart must show.
  const cv::Mat frame = noise_frame(cv::Size(64, 16));
  const uint64_t h = frame_source_hash(frame);
  cv::Mat changed = frame.clone();
  unsigned char* p = changed.ptr();
  const size_t bytes = changed.total() * changed.elemSize();
  for (size_t first = 7; first < 256; first += 8)
    for (size_t second = first + 8; second < bytes; second += 8) {
      p[first] ^= 0x80;
      p[second] ^= 0x80;
      ASSERT_NE(frame_source_hash(changed), h) << first << ", " << second;
      p[first] ^= 0x80;
      p[second] ^= 0x80;
    }
}

TEST(FrameSourceHash, ARegionOfAFrameSeesItsLastRow) {
  // A region of a larger image is not continuous in memory: hashed row by row, to the last.
  const cv::Mat frame = noise_frame(cv::Size(300, 40));
  const cv::Mat region = frame(cv::Rect(13, 5, 200, 30));
  ASSERT_FALSE(region.isContinuous());
  cv::Mat changed = region.clone();
  changed.at<cv::Vec3b>(29, 199)[2] ^= 4;
  EXPECT_NE(frame_source_hash(region), frame_source_hash(changed));
}
