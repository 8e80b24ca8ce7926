#include "candide/track/prefetching_frame_source.h"

namespace candide {

PrefetchingFrameSource::PrefetchingFrameSource(std::unique_ptr<FrameSource> inner, int depth)
    : inner_(std::move(inner)),
      depth_(std::max(depth, 1)),
      frame_count_(inner_->frame_count()),
      fps_(inner_->fps()),
      size_(inner_->size()),
      path_(inner_->path()) {}

PrefetchingFrameSource::~PrefetchingFrameSource() { stop(); }

void PrefetchingFrameSource::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (decoder_.joinable()) decoder_.join();
}

void PrefetchingFrameSource::start(int from) {
  stop();
  ready_.clear();
  next_ = from;
  at_end_ = false;
  problem_.clear();
  reason_ = RecordSource::none;
  stopping_ = false;
  decoder_ = std::thread([this] { decode_loop(); });
}

void PrefetchingFrameSource::decode_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || (!at_end_ && int(ready_.size()) < depth_); });
    if (stopping_) return;
    const int f = next_;
    lock.unlock();
    cv::Mat bgr;
    const bool ok = inner_->read(f, bgr);  // the slow part, outside the lock
    std::string problem = ok ? std::string() : inner_->read_problem();
    const RecordSource reason = ok ? RecordSource::none : inner_->read_problem_reason();
    lock.lock();
    if (stopping_) return;
    if (ok) {
      ready_.emplace_back(f, std::move(bgr));
      ++next_;
    } else {
      at_end_ = true;
      problem_ = std::move(problem);
      reason_ = reason;
    }
    changed_.notify_all();
  }
}

bool PrefetchingFrameSource::read(int index, cv::Mat& bgr) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const int oldest = ready_.empty() ? next_ : ready_.front().first;
    const bool ahead = decoder_.joinable() && index >= oldest && index <= next_ + 2 * depth_;
    if (ahead) {
      for (;;) {
        while (!ready_.empty() && ready_.front().first < index) ready_.pop_front();  // skipped frames
        if (!ready_.empty()) {
          bgr = std::move(ready_.front().second);
          ready_.pop_front();
          changed_.notify_all();
          return true;
        }
        if (at_end_) {
          // The decoder failed at next_ ≤ index. A bad frame inside the media (a problem) does
          // not end it: a reader that skips it asks for a later frame, decoded afresh.
          if (problem_.empty() || index <= next_) return false;
          break;
        }
        changed_.notify_all();
        changed_.wait(lock);
      }
    }
  }
  start(index);
  return read(index, bgr);
}

std::string PrefetchingFrameSource::read_problem() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return at_end_ ? problem_ : std::string();
}

RecordSource PrefetchingFrameSource::read_problem_reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return at_end_ ? reason_ : RecordSource::none;
}

}  // namespace candide
