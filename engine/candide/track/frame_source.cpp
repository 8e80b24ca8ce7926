#include "candide/track/frame_source.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "candide/io/codecs_module.h"
#include "candide/track/frame_source_decoder.h"
#include "candide/track/frame_source_hash.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

namespace fs = std::filesystem;

bool has_image_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"})
    if (ext == e) return true;
  return false;
}

// What is wrong with an image file, found without decoding it, or "" when nothing is. libpng
// and libjpeg print their own complaints on stderr about a damaged file (and libjpeg then
// returns a half-grey picture as if all were well), so the commonest damage, a file cut
// short, is caught here first: a PNG must end with its IEND chunk, a JPEG with its
// end-of-image marker (trailing padding allowed).
std::string image_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return "cannot be opened";
  const std::streamoff size = in.tellg();
  if (size <= 0) return "is empty (0 bytes)";
  auto bytes = [&](std::streamoff from, std::streamoff n) {
    std::string b(static_cast<size_t>(n), '\0');
    in.seekg(from);
    in.read(b.data(), n);
    return b;
  };
  const std::string head = bytes(0, std::min<std::streamoff>(size, 8));
  std::string tail = bytes(size - std::min<std::streamoff>(size, 64), std::min<std::streamoff>(size, 64));
  if (head == "\x89PNG\r\n\x1a\n") {
    if (tail.size() < 12 || tail.compare(tail.size() - 8, 4, "IEND") != 0)
      return "is truncated (a PNG that does not end with its IEND chunk)";
  } else if (head.compare(0, 3, "\xff\xd8\xff") == 0) {
    while (!tail.empty() && (tail.back() == '\0' || tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' '))
      tail.pop_back();
    if (tail.size() < 2 || tail.compare(tail.size() - 2, 2, "\xff\xd9") != 0)
      return "is truncated (a JPEG that does not end with its end-of-image marker)";
  }
  return "";
}

// The image decoded as BGR, or empty when it is damaged (OpenCV's exceptions included).
cv::Mat decode_image(const std::string& path) {
  if (!image_problem(path).empty()) return {};
  return codecs_module().read_image(path, cv::IMREAD_COLOR);
}

// Frames of a folder of images (or a single image), in byte order of their names: zero-padded
// numbering sorts right, and the order does not depend on the locale.
class ImageSequence final : public FrameSource {
 public:
  ImageSequence(std::string path, std::vector<std::string> files) : path_(std::move(path)), files_(std::move(files)) {
    cv::Mat first = read_image(files_[0]);
    size_ = first.size();
    cached_index_ = 0;
    cached_ = first;
  }

  int frame_count() const override { return static_cast<int>(files_.size()); }
  double fps() const override { return 0; }  // images carry no frame rate: 0 means unknown
  cv::Size size() const override { return size_; }
  std::string path() const override { return path_; }

  // A frame whose size differs from the first image's counts as undecodable: everything
  // downstream (the fits, the warps) assumes one image size per sequence.
  bool read(int index, cv::Mat& bgr) override {
    problem_.clear();
    reason_ = RecordSource::none;
    if (index < 0 || index >= frame_count()) return false;
    if (index != cached_index_) {
      cached_index_ = -1;
      cached_ = decode_image(files_[index]);
      const std::string where = "Frame " + std::to_string(index) + " of '" + path_ + "', the image '" + files_[index] + "',";
      if (cached_.empty()) {
        const std::string why = image_problem(files_[index]);
        problem_ = where + " " + (why.empty() ? "cannot be decoded (it is not a PNG, JPEG, BMP or TIFF file)" : why) + ".";
        reason_ = RecordSource::unreadable;
        return false;
      }
      if (cached_.size() != size_) {
        problem_ = where + " is " + std::to_string(cached_.cols) + "×" + std::to_string(cached_.rows) +
                   ", but the folder's first image is " + std::to_string(size_.width) + "×" +
                   std::to_string(size_.height) + ".";
        reason_ = RecordSource::other_size;
        return false;
      }
      cached_index_ = index;
    }
    cached_.copyTo(bgr);
    return true;
  }
  std::string read_problem() const override { return problem_; }
  RecordSource read_problem_reason() const override { return reason_; }

 private:
  std::string path_;
  std::vector<std::string> files_;
  cv::Size size_;
  int cached_index_ = -1;
  cv::Mat cached_;  // the last frame read, so asking twice does not decode twice
  std::string problem_;
  RecordSource reason_ = RecordSource::none;
};

// A forward jump up to this many frames decodes through (grab) instead of seeking: measured
// on the sample 360×288 H.264 files, a seek costs about as much as decoding 20–30 frames.
constexpr int kMaxGrabForward = 24;

// Frames of a video file. Sequential reads decode the next frame; other reads seek. Seeking
// in an mp4 lands on the frame the demuxer's timestamps point to, which for some files is not
// the frame sequential decoding gives. So a seek is trusted only while it agrees: the hash of
// every frame decoded on an exact path from the start is kept (8 bytes a frame), a seek that
// lands on a frame with a known hash must match it, and after one disagreement the source
// stops seeking and reads forward from the start instead (slow, but exact). Setting
// CANDIDE_NO_VIDEO_SEEK=1 forces that from the outset, for files known to seek badly.
class VideoFile final : public FrameSource {
 public:
  explicit VideoFile(std::string path) : path_(std::move(path)) {
    const char* no_seek = std::getenv("CANDIDE_NO_VIDEO_SEEK");
    seek_trusted_ = !(no_seek && *no_seek && std::strcmp(no_seek, "0") != 0);
    if (!reopen())
      throw InputError("The file '" + path_ + "' is neither a video that can be decoded nor an image.");
    const double count = decoder_.frame_count();
    frame_count_ = count >= 1 ? static_cast<int>(count) : -1;
    fps_ = decoder_.fps();
    cv::Mat first;
    if (!read(0, first)) throw InputError("The video '" + path_ + "' opens but its first frame cannot be decoded.");
    size_ = first.size();
  }

  int frame_count() const override { return frame_count_; }
  double fps() const override { return fps_; }
  cv::Size size() const override { return size_; }
  std::string path() const override { return path_; }

  bool read(int index, cv::Mat& bgr) override {
    if (index < 0 || (frame_count_ >= 0 && index >= frame_count_)) return false;
    if (index != cached_index_) {
      cached_index_ = -1;
      if (!decode(index)) return false;
      cached_index_ = index;
    }
    cached_.copyTo(bgr);
    return true;
  }

 private:
  bool reopen() {
    next_ = 0;
    exact_ = true;
    return decoder_.open(path_);
  }

  // Leaves frame `index` in cached_.
  bool decode(int index) {
    const bool near_ahead = index >= next_ && index - next_ <= kMaxGrabForward;
    if (!near_ahead && seek_trusted_) {
      const uint64_t known = static_cast<size_t>(index) < hashes_.size() ? hashes_[index] : 0;
      if (seek_to(index)) {
        if (decoder_.read(&cached_)) {
          ++next_;
          if (known == 0) {
            exact_ = false;  // plausible but unverified: record nothing from here on
            return true;
          }
          if (frame_source_hash(cached_) == known) {
            exact_ = true;
            return true;
          }
          seek_trusted_ = false;  // landed on another frame: this file does not seek exactly
        }
        // Else the frame count was an overestimate; reading forward finds the true end.
      } else {
        seek_trusted_ = false;
      }
      if (!reopen()) return false;
    } else if (!near_ahead && (index < next_ || !exact_)) {
      if (!reopen()) return false;
    }
    while (next_ < index)
      if (!advance(nullptr)) return false;
    return advance(&cached_);
  }

  bool seek_to(int index) {
    next_ = index;
    return decoder_.seek(index);
  }

  // Decodes (into *out) or just grabs the frame at next_. On an exact path it records the
  // frame's hash, and at the end it learns the true length (CAP_PROP_FRAME_COUNT is
  // estimated from the duration and can be off).
  bool advance(cv::Mat* out) {
    const bool ok = decoder_.read(out);
    if (!ok) {
      if (exact_ && (frame_count_ < 0 || next_ < frame_count_)) frame_count_ = next_;
      return false;
    }
    if (out && exact_) {  // skipped frames are not hashed: converting them costs what skipping saves
      if (static_cast<size_t>(next_) >= hashes_.size()) hashes_.resize(next_ + 1, 0);
      hashes_[next_] = frame_source_hash(*out);
    }
    ++next_;
    return true;
  }

  std::string path_;
  FrameSourceDecoder decoder_;
  int next_ = 0;        // index of the frame the next decoder_.read() returns
  bool exact_ = true;   // next_ is known for certain (not just what a seek claimed)
  bool seek_trusted_ = true;
  int frame_count_ = -1;
  double fps_ = 0;
  cv::Size size_;
  std::vector<uint64_t> hashes_;  // 0: not seen (a real hash of 0 just costs one check)
  int cached_index_ = -1;
  cv::Mat cached_;  // the last frame read, so asking twice does not decode twice
};

}  // namespace

std::string frame_read_failure(const FrameSource& source, int index) {
  const std::string why = source.read_problem();
  return why.empty() ? "Frame " + std::to_string(index) + " of '" + source.path() + "' cannot be decoded." : why;
}

cv::Mat read_image(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !fs::exists(path, ec)) throw InputError("The image '" + path + "' does not exist.");
  if (fs::is_directory(path, ec)) throw InputError("The image '" + path + "' is a folder, not a file.");
  const std::string problem = image_problem(path);
  if (!problem.empty()) throw InputError("The image '" + path + "' " + problem + ".");
  cv::Mat bgr = decode_image(path);
  if (bgr.empty())
    throw InputError("The image '" + path + "' cannot be decoded (it is not a PNG, JPEG, BMP or TIFF file).");
  // The texture warp interpolates between pixel neighbours (engine/candide/texture/normalized_image).
  if (bgr.cols < 2 || bgr.rows < 2)
    throw InputError("The image '" + path + "' is " + std::to_string(bgr.cols) + "×" + std::to_string(bgr.rows) +
                     " pixels; a face needs at least 2×2.");
  return bgr;
}

std::unique_ptr<FrameSource> open_frame_source(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty() || !fs::exists(p, ec)) throw InputError("The media '" + path + "' does not exist.");
  if (fs::is_regular_file(p, ec) && fs::file_size(p, ec) == 0 && !ec)
    throw InputError("The media '" + path + "' is empty (0 bytes).");
  if (fs::is_directory(p, ec)) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(p, ec))
      if (entry.is_regular_file(ec) && has_image_extension(entry.path())) files.push_back(entry.path().string());
    if (ec) throw InputError("The folder '" + path + "' cannot be listed: " + ec.message() + ".");
    if (files.empty())
      throw InputError("The folder '" + path + "' holds no images (png, jpg, jpeg, bmp, tif).");
    std::sort(files.begin(), files.end());
    return std::make_unique<ImageSequence>(path, std::move(files));
  }
  if (has_image_extension(p)) return std::make_unique<ImageSequence>(path, std::vector<std::string>{path});
  return std::make_unique<VideoFile>(path);
}

}  // namespace candide
