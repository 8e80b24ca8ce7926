#include "candide/render/frame_writer.h"

#include <cstdio>
#include <opencv2/videoio.hpp>

#include "candide/io/image_file.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {
bool is_folder(const std::string& path) { return !path.empty() && path.back() == '/'; }
}  // namespace

FrameWriter::FrameWriter(const std::string& path, double fps, cv::Size size)
    : path_(path), size_(size), stage_(path, is_folder(path) ? OutputKind::folder : OutputKind::file) {
  if (is_folder(path)) return;
  video_ = std::make_unique<cv::VideoWriter>();
  bool opened = false;
  try {
    opened = video_->open(stage_.path(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps > 0 ? fps : 25.0, size, true);
  } catch (const cv::Exception&) {
    opened = false;
  }
  if (!opened)
    throw InputError("Cannot write the video " + path +
                     " (does the name end in .mp4, .avi or .mov?); end the path with / to write PNG frames instead.");
}

FrameWriter::~FrameWriter() = default;

void FrameWriter::write(const cv::Mat& bgr, int frame) {
  if (bgr.size() != size_) throw std::logic_error("FrameWriter got a frame of the wrong size");
  ++written_;
  if (video_) {
    video_->write(bgr);
    return;
  }
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", frame);
  write_image_file(stage_.path() + name, bgr, "the frame", {}, /*durable=*/false);  // commit syncs them
}

void FrameWriter::finish() {
  if (video_) {
    video_->release();
    cv::VideoCapture check;
    int frames = -1;
    try {
      // The container's index (written last, by release) must list every frame, and the
      // first must decode; reading the index costs milliseconds, not a second decode.
      cv::Mat first;
      if (check.open(stage_.path(), cv::CAP_FFMPEG) && (written_ == 0 || check.read(first)))
        frames = static_cast<int>(check.get(cv::CAP_PROP_FRAME_COUNT));
    } catch (const cv::Exception&) {
      frames = -1;
    }
    if (frames != written_)
      throw InputError("Cannot write the video " + path_ + ": it reads back with " +
                       (frames < 0 ? std::string("no frames") : std::to_string(frames) + " frames") + " of the " +
                       std::to_string(written_) + " written (is the disk full?).");
  }
  stage_.commit();
}

}  // namespace candide
