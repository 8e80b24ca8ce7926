#pragma once
// Decoded frames for the UI thread, least recently used first out, within a memory bound:
// scrubbing back and forth over a long video re-decodes only what fell out, and a 5000-frame
// video never ends up whole in memory.
#include <cstddef>
#include <list>
#include <memory>
#include <opencv2/core.hpp>
#include <unordered_map>

#include "track/frame_source.h"

namespace candide::gui {

class FrameCache {
 public:
  FrameCache(std::unique_ptr<FrameSource> source, size_t max_bytes);

  // Frame `index` as 8-bit BGR (shared, do not modify); empty when it cannot be decoded.
  const cv::Mat& get(int index);

  FrameSource& source() { return *source_; }
  size_t bytes() const { return bytes_; }
  size_t max_bytes() const { return max_bytes_; }
  int cached_count() const { return static_cast<int>(order_.size()); }

 private:
  void evict_until_fits(size_t extra);

  std::unique_ptr<FrameSource> source_;
  size_t max_bytes_;
  size_t bytes_ = 0;
  std::list<int> order_;  // most recently used first
  struct Entry {
    cv::Mat image;
    std::list<int>::iterator where;
  };
  std::unordered_map<int, Entry> entries_;
  cv::Mat empty_;
};

}  // namespace candide::gui
