#pragma once
// dlib's frontal HOG face detector, serialised as dlib::serialize writes it: the bytes dlib
// keeps compressed in its header, decompressed once by the build (engine/tools/
// face_detector_source.cpp) instead of in every process.
#include <cstddef>

namespace candide {

extern const unsigned char kHogFaceDetector[];
extern const std::size_t kHogFaceDetectorSize;

}  // namespace candide
