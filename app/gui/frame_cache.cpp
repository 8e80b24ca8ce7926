#include "gui/frame_cache.h"

namespace candide::gui {

FrameCache::FrameCache(std::unique_ptr<FrameSource> source, size_t max_bytes)
    : source_(std::move(source)),
      frame_count_(source_->frame_count()),
      frame_size_(source_->size()),
      max_bytes_(max_bytes) {
  worker_ = std::thread([this] { run(); });
}

FrameCache::~FrameCache() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

cv::Mat FrameCache::peek(int index) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(index);
  if (it != entries_.end()) {
    order_.splice(order_.begin(), order_, it->second.where);
    return it->second.image;
  }
  if (!failed_.count(index) && index >= 0 && index < frame_count_ && wanted_ != index) {
    wanted_ = index;
    wake_.notify_one();
  }
  return cv::Mat();
}

bool FrameCache::failed(int index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_.count(index) > 0;
}

bool FrameCache::pending(int index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !known_locked(index) && index >= 0 && index < frame_count_;
}

bool FrameCache::idle() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return wanted_ < 0 && !working_;
}

size_t FrameCache::bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

int FrameCache::cached_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(order_.size());
}

void FrameCache::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || wanted_ >= 0; });
    if (stop_) return;
    const int first = wanted_;
    working_ = true;
    // The requested frame, then a few after it for as long as no new request arrives.
    for (int index = first; index < first + 1 + kReadAhead && index < frame_count_; ++index) {
      if (index != first && (stop_ || wanted_ != first)) break;
      if (known_locked(index)) continue;
      lock.unlock();
      cv::Mat bgr;
      const bool ok = source_->read(index, bgr) && !bgr.empty();
      lock.lock();
      if (ok) insert_locked(index, std::move(bgr));
      else failed_.insert(index);
    }
    if (wanted_ == first) wanted_ = -1;
    working_ = false;
  }
}

void FrameCache::insert_locked(int index, cv::Mat bgr) {
  if (entries_.count(index)) return;
  const size_t size = bgr.total() * bgr.elemSize();
  evict_until_fits_locked(size);
  order_.push_front(index);
  bytes_ += size;
  entries_[index] = Entry{std::move(bgr), order_.begin()};
}

void FrameCache::evict_until_fits_locked(size_t extra) {
  // Keep at least the frame being added, even if one frame alone exceeds the bound. Frames
  // the UI still holds stay alive through their shared headers.
  while (!order_.empty() && bytes_ + extra > max_bytes_) {
    auto it = entries_.find(order_.back());
    bytes_ -= it->second.image.total() * it->second.image.elemSize();
    entries_.erase(it);
    order_.pop_back();
  }
}

}  // namespace candide::gui
