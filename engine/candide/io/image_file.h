#pragma once
// Writing an image, checked end to end. The picture is encoded in memory (OpenCV picks the
// format by the extension) and the bytes written by write_file_atomically, so a full disk or
// a missing folder is one sentence naming the file, libpng never prints "Write Error" of its
// own, and an unknown extension is refused before anything else is written.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace candide {

// Throws InputError naming `path` (and `what`, e.g. "the overlay") when OpenCV has no
// encoder for its extension. Call it before the work whose result the image holds.
void check_image_extension(const std::string& path, const std::string& what);

// Encodes `image` by the extension of `path` and writes it atomically; throws InputError
// with one sentence when it cannot.
// `durable` false: written in place without a sync, for a file inside a staged folder.
void write_image_file(const std::string& path, const cv::Mat& image, const std::string& what,
                      const std::vector<int>& params = {}, bool durable = true);

}  // namespace candide
