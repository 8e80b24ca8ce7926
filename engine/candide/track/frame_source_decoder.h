#pragma once
// One video file decoded by FFmpeg's libavformat and libavcodec, its frames converted to 8-bit
// BGR by libswscale as OpenCV 4.6's FFmpeg backend converts them (bicubic, then turned by the
// stream's display matrix), so the pixels are OpenCV's to the bit, with one decoding thread
// (FFmpeg's frame threads cost CPU to hand frames over; the decoding already runs ahead on its
// own thread, track/prefetching_frame_source.h). Measured on franck.mp4's 4800 frames: 1.11 s
// of CPU against 1.78 s through OpenCV's backend. OpenCV's videoio is not linked at all: videos
// are written through the codecs module, opened only when needed (io/codecs_module.h).
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace candide {

class FrameSourceDecoder {
 public:
  FrameSourceDecoder();
  ~FrameSourceDecoder();
  FrameSourceDecoder(const FrameSourceDecoder&) = delete;
  FrameSourceDecoder& operator=(const FrameSourceDecoder&) = delete;

  // Opens (or reopens at its first frame) the file; false when it holds no video stream
  // that FFmpeg can decode. FFmpeg's own messages stay quiet unless OPENCV_FFMPEG_LOGLEVEL
  // asks for them (the variable OpenCV's backend reads, so a user's setting keeps working).
  bool open(const std::string& path);
  // The next frame, converted into `bgr` (or only decoded, when null); false at the end.
  bool read(cv::Mat* bgr);
  // Positions the stream by its timestamps so that the next read returns frame `index`
  // (counted from the first frame, at the stream's frame rate). False when the timestamps
  // cannot place it; whether a seek landed right is for the caller to check.
  bool seek(int index);
  // As OpenCV's CAP_PROP_FRAME_COUNT (the stream's count, else its duration × fps) and
  // CAP_PROP_FPS: estimates from the header, which sequential decoding may correct.
  double frame_count() const;
  double fps() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace candide
