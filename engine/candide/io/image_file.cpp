#include "candide/io/image_file.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "candide/io/atomic_file.h"
#include "candide/util/input_error.h"

namespace candide {

void check_image_extension(const std::string& path, const std::string& what) {
  const std::string ext = std::filesystem::path(path).extension().string();
  bool ok = !ext.empty();
  try {
    ok = ok && cv::haveImageWriter(path);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok)
    throw InputError("Cannot write " + what + " '" + path + "': '" + (ext.empty() ? std::string("(no extension)") : ext) +
                     "' is not an image format this build writes (use .png).");
}

void write_image_file(const std::string& path, const cv::Mat& image, const std::string& what,
                      const std::vector<int>& params, bool durable) {
  check_image_extension(path, what);
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(std::filesystem::path(path).extension().string(), image, bytes, params);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError("Cannot encode " + what + " '" + path + "'.");
  const std::string content(bytes.begin(), bytes.end());
  if (durable)
    write_file_atomically(path, content);
  else
    write_file_checked(path, content);
}

}  // namespace candide
