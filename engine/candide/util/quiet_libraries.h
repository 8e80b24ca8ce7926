#pragma once
// The libraries we call (OpenCV, its FFmpeg and GStreamer back ends) print their own warnings
// on stderr, ahead of the one sentence the tool says about the same failure. Called once at
// start-up, before any of them runs. A level the user set in the environment (to debug a
// file: OPENCV_LOG_LEVEL, OPENCV_FFMPEG_LOGLEVEL) is kept.
namespace candide {

void quiet_libraries();

}  // namespace candide
