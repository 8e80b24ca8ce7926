#include "candide/io/image_file.h"

#include <filesystem>

#include "candide/io/atomic_file.h"
#include "candide/io/codecs_module.h"
#include "candide/util/input_error.h"

namespace candide {

void check_image_extension(const std::string& path, const std::string& what) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty() || !codecs_module().has_image_writer(path))
    throw InputError("Cannot write " + what + " '" + path + "': '" + (ext.empty() ? std::string("(no extension)") : ext) +
                     "' is not an image format this build writes (use .png).");
}

void write_image_file(const std::string& path, const cv::Mat& image, const std::string& what,
                      const std::vector<int>& params, bool durable) {
  check_image_extension(path, what);
  std::vector<unsigned char> bytes;
  if (!codecs_module().encode_image(std::filesystem::path(path).extension().string(), image, params, bytes))
    throw InputError("Cannot encode " + what + " '" + path + "'.");
  const std::string content(bytes.begin(), bytes.end());
  if (durable)
    write_file_atomically(path, content);
  else
    write_file_checked(path, content);
}

}  // namespace candide
