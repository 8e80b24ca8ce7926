#include "black_span_folder.h"

#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "candide/track/frame_source.h"

namespace candide::test {

std::string folder_with_black_span(const std::string& dir) {
  const std::string frames = dir + "/frames";
  std::filesystem::create_directories(frames);
  auto source = open_frame_source(std::string(CANDIDE_ASSETS_DIR) + "/media/franck.mp4");
  for (int f = 0; f < kBlackSpanFrames; ++f) {
    cv::Mat m;
    EXPECT_TRUE(source->read(f, m)) << "franck.mp4 frame " << f;
    if (f >= kBlackSpanBegin && f < kBlackSpanEnd) m.setTo(cv::Scalar::all(0));
    char name[32];
    std::snprintf(name, sizeof name, "/%06d.png", f);
    EXPECT_TRUE(cv::imwrite(frames + name, m)) << frames + name;
  }
  return frames;
}

}  // namespace candide::test
