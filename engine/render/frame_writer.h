#pragma once
// FrameWriter: rendered frames to a video (MPEG-4 part 2, fourcc mp4v, which Debian's OpenCV
// writes without extra codecs) or, when the path ends with '/', to a folder of PNGs named by
// frame number (000042.png) — lossless, for comparing runs.
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace cv {
class VideoWriter;
}

namespace candide {

class FrameWriter {
 public:
  // Throws InputError with one sentence when the output cannot be created.
  FrameWriter(const std::string& path, double fps, cv::Size size);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // `bgr` must have the size given at construction; `frame` names the PNG.
  void write(const cv::Mat& bgr, int frame);
  bool writes_folder() const { return !video_; }

 private:
  std::string path_;
  cv::Size size_;
  std::unique_ptr<cv::VideoWriter> video_;
};

}  // namespace candide
