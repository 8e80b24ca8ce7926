#include "gui/frame_cache.h"

namespace candide::gui {

FrameCache::FrameCache(std::unique_ptr<FrameSource> source, size_t max_bytes)
    : source_(std::move(source)), max_bytes_(max_bytes) {}

const cv::Mat& FrameCache::get(int index) {
  auto it = entries_.find(index);
  if (it != entries_.end()) {
    order_.splice(order_.begin(), order_, it->second.where);
    return it->second.image;
  }
  cv::Mat bgr;
  if (!source_->read(index, bgr) || bgr.empty()) return empty_;
  const size_t size = bgr.total() * bgr.elemSize();
  evict_until_fits(size);
  order_.push_front(index);
  bytes_ += size;
  Entry& entry = entries_[index];
  entry = Entry{std::move(bgr), order_.begin()};
  return entry.image;
}

void FrameCache::evict_until_fits(size_t extra) {
  // Keep at least the frame being added, even if one frame alone exceeds the bound.
  while (!order_.empty() && bytes_ + extra > max_bytes_) {
    auto it = entries_.find(order_.back());
    bytes_ -= it->second.image.total() * it->second.image.elemSize();
    entries_.erase(it);
    order_.pop_back();
  }
}

}  // namespace candide::gui
