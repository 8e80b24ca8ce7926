#pragma once
// σ for a video from the landmark detector over its first frames, not from the start frame
// alone: one frontal view leaves the shape units that need depth to be seen at their prior
// and lets one frame's detection noise into σ; a few views spread over the first seconds,
// as the head moves, see more of the face. The 68 points of every frame the detector finds
// a face in go into the one-σ fit over many frames (fit/shape_from_landmarks.h), each point
// weighted as the one-frame start weights it (adapt/ibug68_start.h), from the mean shape.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "candide/model/shape_basis.h"
#include "candide/track/frame_source.h"

namespace candide {

// `track --detect`'s and `eval --start detect`'s --shape-frames default, and the span the
// frames are spread over.
inline constexpr int kShapeFrames = 1;
inline constexpr double kShapeSeconds = 2.0;

// `count` frames, the first `start`, the others spread evenly over the next `seconds` of the
// media (before `start` when `backward`), kept inside [0, frame_count); fewer when the media
// is shorter. An unknown fps counts as 25.
std::vector<int> shape_sample_frames(int start, int count, double seconds, double fps, int frame_count, bool backward);

struct VideoShape {
  Eigen::VectorXd sigma;         // all model shape units
  std::vector<int> frames;       // the frames whose points were fitted (the others had no face)
  Eigen::VectorXd start_b;       // the start frame's pose and AUs under σ, when it had a face
  std::vector<int> units_at_bound;
};

// The detector on each of `frames` (frames[0] the start), then one σ for all from the mean
// shape (basis' free units; its σ is ignored). Nothing, with `why`, when no frame has a face.
std::optional<VideoShape> shape_from_first_frames(const ShapeBasis& basis, FrameSource& source,
                                                  const std::vector<int>& frames, std::string* why = nullptr);

}  // namespace candide
