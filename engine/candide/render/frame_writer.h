#pragma once
// FrameWriter: rendered frames to a video (MPEG-4 part 2, fourcc mp4v, which Debian's OpenCV
// writes without extra codecs) or, when the path ends with '/', to a folder of PNGs named by
// frame number (000042.png) — lossless, for comparing runs. Either is staged beside the
// target (io/staged_output) and moved into place by finish() only when every frame is
// written and the video reads back whole, so a failed render leaves the previous output.
// The video is written by OpenCV's writer through the codecs module (io/codecs_module.h) and
// read back by our FFmpeg decoder (track/frame_source_decoder.h).
#include <opencv2/core.hpp>
#include <string>

#include "candide/io/staged_output.h"

namespace candide {

class FrameWriter {
 public:
  // Throws InputError with one sentence when the output cannot be created.
  FrameWriter(const std::string& path, double fps, cv::Size size);
  ~FrameWriter();  // without finish(): the staged frames are discarded, the target untouched
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // `bgr` must have the size given at construction; `frame` names the PNG.
  void write(const cv::Mat& bgr, int frame);
  // Closes the video, checks that its index lists every frame written and the first decodes (the video writer
  // reports no write errors of its own: a full disk shows as a short or unreadable file),
  // and moves the output into place. Throws InputError naming the output when it cannot.
  void finish();

 private:
  std::string path_;
  cv::Size size_;
  StagedOutput stage_;
  void* video_ = nullptr;                // the module's open writer; null for a folder or once closed
  int written_ = 0;
};

}  // namespace candide
