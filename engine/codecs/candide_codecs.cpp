// The codecs module (io/codecs_table.h): OpenCV's image codecs and video writer behind a table
// of plain functions, so that only processes that read or write an image, or write a video,
// load imgcodecs and videoio and the ~105 libraries behind them (issue 26).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "candide/io/codecs_table.h"

namespace {

cv::Mat read_image(const std::string& path, int flags) {
  try {
    return cv::imread(path, flags);
  } catch (const cv::Exception&) {
    return {};
  }
}

bool encode_image(const std::string& extension, const cv::Mat& image, const std::vector<int>& params,
                  std::vector<unsigned char>& bytes) {
  try {
    return cv::imencode(extension, image, bytes, params);
  } catch (const cv::Exception&) {
    return false;
  }
}

bool has_image_writer(const std::string& path) {
  try {
    return cv::haveImageWriter(path);
  } catch (const cv::Exception&) {
    return false;
  }
}

void* open_video(const std::string& path, const char* codec, double fps, cv::Size size) {
  auto* video = new cv::VideoWriter;
  bool opened = false;
  try {
    opened = video->open(path, cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), fps, size, true);
  } catch (const cv::Exception&) {
    opened = false;
  }
  if (opened) return video;
  delete video;
  return nullptr;
}

void write_video(void* video, const cv::Mat& bgr) {
  try {
    static_cast<cv::VideoWriter*>(video)->write(bgr);
  } catch (const cv::Exception&) {
    // A frame the writer refused shows as a short video, which the caller's read-back check
    // reports (render/frame_writer.h).
  }
}

void close_video(void* video) {
  auto* writer = static_cast<cv::VideoWriter*>(video);
  try {
    writer->release();
  } catch (const cv::Exception&) {
    // As for write_video: the read-back check names the failure.
  }
  delete writer;
}

constexpr candide::CodecsTable kTable = {candide::kCodecsTableVersion, read_image,  encode_image,
                                         has_image_writer,            open_video, write_video,
                                         close_video};

}  // namespace

extern "C" __attribute__((visibility("default"))) const candide::CodecsTable* candide_codecs_table() { return &kTable; }
