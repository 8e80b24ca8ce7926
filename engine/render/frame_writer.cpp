#include "render/frame_writer.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "util/input_error.h"

namespace candide {

FrameWriter::FrameWriter(const std::string& path, double fps, cv::Size size) : path_(path), size_(size) {
  if (!path.empty() && path.back() == '/') {
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec || !std::filesystem::is_directory(path))
      throw InputError("Cannot create the output folder " + path + ": " + ec.message() + ".");
    return;
  }
  video_ = std::make_unique<cv::VideoWriter>();
  if (!video_->open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps > 0 ? fps : 25.0, size, true))
    throw InputError("Cannot write the video " + path +
                     " (is the folder there, and does the name end in .mp4, .avi or .mov?); end the path with / "
                     "to write PNG frames instead.");
}

FrameWriter::~FrameWriter() = default;

void FrameWriter::write(const cv::Mat& bgr, int frame) {
  if (bgr.size() != size_) throw std::logic_error("FrameWriter got a frame of the wrong size");
  if (video_) {
    video_->write(bgr);
    return;
  }
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", frame);
  const std::string file = path_ + name;
  if (!cv::imwrite(file, bgr)) throw InputError("Cannot write " + file + " (disk full or no permission?).");
}

}  // namespace candide
