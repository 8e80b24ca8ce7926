#pragma once
// What happens in front of the camera over spans of frames (`synth --black-frames`,
// `--occlude`), for sequences with work in them (issue 27). Each span is A:B, frames A … B−1,
// as `--frames` reads it.
//   occlusion     a flat grey box over the lower part of the face — the mouth and the chin, as
//                 a hand held over the mouth — placed on each frame from its true vertices, so
//                 it moves with the head. It is part of the scene: drawn after the face and
//                 before the camera's lighting, blur and noise (synth/frame_degradation.h).
//   black frames  the whole frame 0, after the camera: a cut to black, dropped frames.
// Neither changes the truth: truth.csv gives the head's true pose and vertices on every frame,
// behind the box and behind the black alike. What that truth means on those frames: an
// occluded frame's hidden vertices are where the head puts them, which is what a person
// annotating it places from the visible face (the iBUG convention for occluded points), so an
// evaluation measures them like any other; a black frame shows no face, so nothing on it can
// be annotated or checked, and an evaluation leaves it out (a track is right to call it lost).
// The spans are recorded in synth.json ("black_frames", "occluded_frames": [[A, B], …]).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace candide {

struct FrameSpan {
  int begin = 0, end = 0;  // frames begin … end−1
  bool contains(int f) const { return f >= begin && f < end; }
};

struct SpanDegradation {
  std::vector<FrameSpan> black, occluded;
  bool is_black(int f) const;
  bool is_occluded(int f) const;
};

// "A:B,C:D": spans within 0 … frames−1, each non-empty; one InputError sentence naming
// `option` otherwise. Overlapping spans are allowed (they are one longer span).
std::vector<FrameSpan> parse_frame_spans(const std::string& text, const std::string& option, int frames);

// The occluder on a frame whose true projected vertices are `vertices` (2×n, pixels): the
// width of the face's extent, from 55 % of its height down to 5 % of it below the chin.
cv::Rect occluder_box(const Eigen::Matrix2Xd& vertices);

// Draws the occluder (grey 128 in every channel) into `image`, clipped to it.
void occlude_face(const Eigen::Matrix2Xd& vertices, cv::Mat& image);

// synth.json's record of the spans, and its reading (missing keys: no such span).
void write_spans(const SpanDegradation& s, nlohmann::json& settings);
SpanDegradation spans_from_settings(const nlohmann::json& settings);

}  // namespace candide
