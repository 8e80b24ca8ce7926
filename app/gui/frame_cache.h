#pragma once
// Decoded frames for the UI thread, decoded on a worker of their own. The UI asks with
// peek(): a frame already decoded comes back at once; any other is queued for the worker
// and peek() returns nothing, so the UI draws a placeholder (the last frame it showed)
// instead of waiting for a seek into a video. Least recently used frames leave first,
// within a memory bound: scrubbing back and forth over a long video re-decodes only what
// fell out, and a 5000-frame video never ends up whole in memory. After each requested
// frame the worker decodes a few following ones while it is idle, since sequential reads
// are cheap and the view usually moves forward (stepping, or following a propagation).
#include <condition_variable>
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <set>
#include <thread>
#include <unordered_map>

#include "candide/track/frame_source.h"

namespace candide::gui {

class FrameCache {
 public:
  // Starts the decoding worker; `source` is the worker's alone from here on.
  FrameCache(std::unique_ptr<FrameSource> source, size_t max_bytes);
  ~FrameCache();  // stops and joins the worker
  FrameCache(const FrameCache&) = delete;
  FrameCache& operator=(const FrameCache&) = delete;

  // Frame `index` as 8-bit BGR when it is decoded (a shared header: do not modify the
  // pixels); otherwise queues it (the newest request goes first) and returns an empty Mat.
  // Never blocks on decoding.
  cv::Mat peek(int index);
  // True when `index` was tried and cannot be decoded (peek will stay empty).
  bool failed(int index) const;
  // True while a requested frame is neither decoded nor known to fail.
  bool pending(int index) const;
  // True when the worker has nothing queued and is not decoding (read-ahead included).
  bool idle() const;

  int frame_count() const { return frame_count_; }
  cv::Size frame_size() const { return frame_size_; }
  size_t bytes() const;
  size_t max_bytes() const { return max_bytes_; }
  int cached_count() const;

 private:
  void run();
  void insert_locked(int index, cv::Mat bgr);
  void evict_until_fits_locked(size_t extra);
  bool known_locked(int index) const { return entries_.count(index) > 0 || failed_.count(index) > 0; }

  static constexpr int kReadAhead = 3;

  std::unique_ptr<FrameSource> source_;  // the worker's only
  const int frame_count_;
  const cv::Size frame_size_;
  const size_t max_bytes_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  int wanted_ = -1;  // the newest request not yet served
  bool working_ = false;
  size_t bytes_ = 0;
  std::list<int> order_;  // most recently used first
  struct Entry {
    cv::Mat image;
    std::list<int>::iterator where;
  };
  std::unordered_map<int, Entry> entries_;
  std::set<int> failed_;
  std::thread worker_;
};

}  // namespace candide::gui
