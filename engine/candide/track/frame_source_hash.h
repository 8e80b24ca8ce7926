#pragma once
// The fingerprint a video FrameSource keeps of every frame it decodes on an exact path, so
// that a later seek landing on another frame is caught (engine/candide/track/frame_source.cpp).
#include <cstdint>
#include <opencv2/core.hpp>

namespace candide {

// A 64-bit hash of every byte of the image: any one byte changed anywhere changes it (each
// step is invertible), and frames that differ in more places collide with odds about 2^-64.
uint64_t frame_source_hash(const cv::Mat& image);

}  // namespace candide
