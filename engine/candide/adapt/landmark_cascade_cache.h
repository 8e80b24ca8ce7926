#pragma once
// The shape predictor as read once, kept on disk in the reader's own flat layout, so that a
// later process maps it instead of decoding dlib's 95 MB file again (issue 26: decoding it and
// backing its 44 MB of leaf values with fresh memory cost 0.15–0.25 s of CPU on every start,
// mapping the cached layout ~0.01 s). The cache is only ever a copy: it is found by a key of
// the model file (its size, modification time and the bytes of its head and tail), checked
// whole (sizes, every index the prediction follows) before use, written to a temporary file and
// renamed into place; a cache that is missing, stale, damaged or cannot be written is passed
// over and the model file read, so it never changes a prediction.
//
// It lives in $XDG_CACHE_HOME/candide, else $HOME/.cache/candide; with neither there is none.
#include <optional>
#include <string>

#include "candide/adapt/landmark_cascade.h"

namespace candide {

// The cascade of dlib's shape-predictor `file`: the cached copy when it matches the file, else
// read_landmark_cascade(file), which is then cached. Nothing (with `why`) when the model file
// cannot be read.
std::optional<LandmarkCascade> cached_landmark_cascade(const std::string& file, std::string* why);

// Where the cache of `file` is (empty: no cache directory), for tests and for a person who
// wants to remove it.
std::string landmark_cascade_cache_path(const std::string& file);

}  // namespace candide
