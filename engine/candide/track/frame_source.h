#pragma once
// FrameSource: frames of a video file (FFmpeg, the pixels of OpenCV's VideoCapture:
// track/frame_source_decoder.h) or of a folder of images (in name order), decoded one at a
// time, never all held in memory.
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "candide/core/frame_record.h"

namespace candide {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual int frame_count() const = 0;  // -1 if unknown
  virtual double fps() const = 0;
  virtual cv::Size size() const = 0;
  // Reads frame `index` as 8-bit BGR. Sequential reads are fast; seeking backwards in a
  // video reopens or seeks. Returns false past the end or when the frame cannot be decoded.
  virtual bool read(int index, cv::Mat& bgr) = 0;
  virtual std::string path() const = 0;
  // Why the last read that returned false failed, as one sentence naming the file, when the
  // frame is inside the media (an image of a folder that is damaged or of another size);
  // "" when it was the media's end. A reader that gets false checks this before taking it
  // for the end, so a bad frame in the middle is an error, never an early end.
  virtual std::string read_problem() const { return ""; }
  // The same problem as a record's `source` when the frame is skipped as lost (track
  // --skip-unreadable): unreadable (damaged, not an image) or other_size; none when there is
  // no problem.
  virtual RecordSource read_problem_reason() const { return RecordSource::none; }
};

// The sentence for a frame `index` that `source.read` refused: its read_problem(), or that
// the frame cannot be decoded.
std::string frame_read_failure(const FrameSource& source, int index);

// Opens a video file or an image folder; throws InputError with one sentence when the media
// is missing, empty or cannot be decoded.
std::unique_ptr<FrameSource> open_frame_source(const std::string& path);

// Reads one image as 8-bit BGR; throws InputError with one sentence naming it when it is
// missing, empty, truncated (a PNG or JPEG without its end marker) or cannot be decoded.
// The checks come before decoding, so libpng and libjpeg print nothing of their own.
cv::Mat read_image(const std::string& path);

}  // namespace candide
