#pragma once
// A FrameSource that decodes ahead on its own thread: while the tracker adapts frame f, the
// next few frames are being decoded, so a batch's tracking no longer waits for the decoder
// (about a fifth of a frame's time for the exhaustive search on the sample video; see
// tests/bench/RESULTS.md and tests/bench/decode_ahead_bench.cpp). Reads in increasing order are
// served from the queue; any other read (backwards, or a jump far ahead) restarts the
// decoding there. Frames come out exactly as the wrapped source decodes them.
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "candide/track/frame_source.h"

namespace candide {

class PrefetchingFrameSource : public FrameSource {
 public:
  // `depth`: frames decoded ahead at most (each a full BGR frame in memory).
  explicit PrefetchingFrameSource(std::unique_ptr<FrameSource> inner, int depth = 8);
  ~PrefetchingFrameSource() override;
  PrefetchingFrameSource(const PrefetchingFrameSource&) = delete;
  PrefetchingFrameSource& operator=(const PrefetchingFrameSource&) = delete;

  int frame_count() const override { return frame_count_; }
  double fps() const override { return fps_; }
  cv::Size size() const override { return size_; }
  std::string path() const override { return path_; }
  bool read(int index, cv::Mat& bgr) override;
  // The wrapped source's reason for the frame where decoding stopped (a damaged or
  // mismatched image inside the media), so that it is not taken for the media's end.
  std::string read_problem() const override;
  RecordSource read_problem_reason() const override;

 private:
  void start(int from);  // the decoder thread from frame `from` on (stops a running one)
  void stop();
  void decode_loop();

  std::unique_ptr<FrameSource> inner_;  // touched only by the decoder thread while it runs
  const int depth_;
  int frame_count_;
  double fps_;
  cv::Size size_;
  std::string path_;

  std::thread decoder_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<int, cv::Mat>> ready_;  // decoded frames, consecutive, oldest first
  int next_ = 0;          // the next frame the decoder reads
  bool at_end_ = false;   // frame next_ could not be decoded: nothing after it is
  std::string problem_;   // the wrapped source's read_problem() for frame next_, when at_end_
  RecordSource reason_ = RecordSource::none;  // and its read_problem_reason()
  bool stopping_ = false;
};

}  // namespace candide
