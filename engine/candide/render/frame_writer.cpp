#include "candide/render/frame_writer.h"

#include <cstdio>

#include "candide/io/codecs_module.h"
#include "candide/io/image_file.h"
#include "candide/track/frame_source_decoder.h"
#include "candide/util/input_error.h"

namespace candide {

namespace {
bool is_folder(const std::string& path) { return !path.empty() && path.back() == '/'; }
}  // namespace

FrameWriter::FrameWriter(const std::string& path, double fps, cv::Size size)
    : path_(path), size_(size), stage_(path, is_folder(path) ? OutputKind::folder : OutputKind::file) {
  if (is_folder(path)) return;
  video_ = codecs_module().open_video(stage_.path(), "mp4v", fps > 0 ? fps : 25.0, size);
  if (!video_)
    throw InputError("Cannot write the video " + path +
                     " (does the name end in .mp4, .avi or .mov?); end the path with / to write PNG frames instead.");
}

FrameWriter::~FrameWriter() {
  if (video_) codecs_module().close_video(video_);
}

void FrameWriter::write(const cv::Mat& bgr, int frame) {
  if (bgr.size() != size_) throw std::logic_error("FrameWriter got a frame of the wrong size");
  ++written_;
  if (video_) {
    codecs_module().write_video(video_, bgr);
    return;
  }
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", frame);
  write_image_file(stage_.path() + name, bgr, "the frame", {}, /*durable=*/false);  // commit syncs them
}

void FrameWriter::finish() {
  if (video_) {
    codecs_module().close_video(video_);
    video_ = nullptr;
    // The container's index (written last, by the close) must list every frame, and the
    // first must decode; reading the index costs milliseconds, not a second decode.
    FrameSourceDecoder check;
    int frames = -1;
    if (check.open(stage_.path()) && (written_ == 0 || check.read(nullptr)))
      frames = static_cast<int>(check.frame_count());
    if (frames != written_)
      throw InputError("Cannot write the video " + path_ + ": it reads back with " +
                       (frames < 0 ? std::string("no frames") : std::to_string(frames) + " frames") + " of the " +
                       std::to_string(written_) + " written (is the disk full?).");
  }
  stage_.commit();
}

}  // namespace candide
