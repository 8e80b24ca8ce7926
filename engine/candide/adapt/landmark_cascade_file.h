#pragma once
// Reads dlib's shape-predictor file (shape_predictor_68_face_landmarks.dat) into a
// LandmarkCascade, in one pass over the mapped file. The file is dlib's serialisation of
// dlib::shape_predictor: a version (1); the initial shape (a float column); per cascade level
// its trees, each its splits (two feature indices and a float threshold) and its leaf vectors;
// then per level the feature pixels' anchor points, then their offsets. Integers are dlib's
// variable-length form (a byte giving the length, and the sign for signed types, then the
// bytes, least significant first); a float is a signed 64-bit mantissa and a signed 16-bit
// exponent in that form, its value ldexp(mantissa, exponent). Nearly every float of the model
// is one 6-byte pattern (a 3-byte mantissa and a 1-byte negative exponent), which is read
// without the general decoding: a fraction of dlib's 0.55 s for the 95 MB file (0.14–0.27 s
// of CPU in a whole `track` process here, page faults of the mapped file included), and the
// start reads even that only once: later starts map landmark_cascade_cache.h's copy.
#include <optional>
#include <string>

#include "candide/adapt/landmark_cascade.h"

namespace candide {

// The cascade in `file`, or nothing with `why` (a phrase: "it is truncated", …) when the file
// cannot be opened or is not a shape predictor this reader understands.
std::optional<LandmarkCascade> read_landmark_cascade(const std::string& file, std::string* why);

}  // namespace candide
