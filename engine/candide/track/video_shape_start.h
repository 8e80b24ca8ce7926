#pragma once
// σ for a video from the landmark detector over its first frames, not from the start frame
// alone: one frontal view leaves the shape units that need depth to be seen at their prior
// and lets one frame's detection noise into σ; a few views spread over the first seconds,
// as the head moves, see more of the face. The 68 points of every frame the detector finds
// a face in go into the one-σ fit over many frames (fit/shape_from_landmarks.h), each point
// weighted as the one-frame start weights it (adapt/ibug68_start.h), from the mean shape.
#include <Eigen/Core>
#include <optional>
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
  Eigen::VectorXd start_b;       // the start frame's pose and AUs under σ
  std::vector<int> units_at_bound;
};

// One σ for `frames` (frames[0] the start) from the mean shape (basis' free units; its σ is
// ignored). The start frame's 68 points are `start_points`, what the caller's own detection
// gave (so the start frame is neither decoded nor detected again); the detector runs on each
// other frame, and a frame it finds no face in is left out. `frames` must not be empty.
VideoShape shape_from_first_frames(const ShapeBasis& basis, FrameSource& source, const std::vector<int>& frames,
                                   const Eigen::Matrix2Xd& start_points);

// What `track --detect` and `eval --start detect` do with --shape-frames: `count` frames from
// `start` (shape_sample_frames over kShapeSeconds, at the media's fps and length), then
// shape_from_first_frames. Nothing when count ≤ 1 or `start_points` is empty (the landmark
// detector did not make the start, so there are no points to fit σ to): the one-frame start
// stands.
std::optional<VideoShape> video_shape_start(const ShapeBasis& basis, FrameSource& source, int start,
                                            const Eigen::Matrix2Xd& start_points, int count, bool backward);

}  // namespace candide
