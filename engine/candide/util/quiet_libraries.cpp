#include "candide/util/quiet_libraries.h"

#include <cstdlib>
#include <opencv2/core/utils/logger.hpp>

namespace candide {

void quiet_libraries() {
  if (!std::getenv("OPENCV_LOG_LEVEL")) cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0);  // AV_LOG_QUIET, read when a video first opens
  // Videos are read and written through FFmpeg; without this a video that FFmpeg cannot
  // write is retried through GStreamer, which then prints its own warnings.
  ::setenv("OPENCV_VIDEOIO_PRIORITY_GSTREAMER", "0", /*overwrite=*/0);
}

}  // namespace candide
