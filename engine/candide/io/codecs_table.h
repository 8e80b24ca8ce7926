#pragma once
// The interface between the engine and its codecs module (engine/codecs/candide_codecs.cpp), the
// one library that links OpenCV's imgcodecs and videoio. Those two bring ~105 of the 254 shared
// libraries a `candide` process loaded (gdal, gdcm, heif, gstreamer…): the dynamic loader's
// relocations of them cost ~0.11 s of CPU at every start, a sixth of a whole AAM track of
// cap13_edit2.mp4 (issue 26). The module is opened with dlopen only when an image is read or
// written or a video written (io/codecs_module.h); videos are read by FFmpeg directly.
//
// Plain functions over OpenCV's own types: both sides link the same opencv_core. No exception
// crosses the boundary; OpenCV's are caught inside and reported as an empty image or false.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace candide {

struct CodecsTable {
  int version;  // kCodecsTableVersion of the module's build; a mismatch is refused
  // cv::imread(path, flags); empty when OpenCV cannot read it.
  cv::Mat (*read_image)(const std::string& path, int flags);
  // cv::imencode(extension, image, bytes, params); false when it cannot.
  bool (*encode_image)(const std::string& extension, const cv::Mat& image, const std::vector<int>& params,
                       std::vector<unsigned char>& bytes);
  // cv::haveImageWriter(path): whether the extension of `path` has an encoder.
  bool (*has_image_writer)(const std::string& path);
  // A cv::VideoWriter opened on `path` with the fourcc of `codec` (4 characters), or null.
  void* (*open_video)(const std::string& path, const char* codec, double fps, cv::Size size);
  void (*write_video)(void* video, const cv::Mat& bgr);
  // Releases the writer (the container's index is written then) and frees it.
  void (*close_video)(void* video);
};

constexpr int kCodecsTableVersion = 1;
// The module's one exported symbol: extern "C" const CodecsTable* candide_codecs_table().
constexpr const char* kCodecsTableSymbol = "candide_codecs_table";

}  // namespace candide
