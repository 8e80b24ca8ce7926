#pragma once
// What a camera does to a rendered frame, applied after rendering so the truth is unchanged:
// a lighting change (a smooth gain over time, on the whole scene), optical blur, and sensor
// noise, in that order. Each is off at 0; each frame's noise is drawn from (seed, frame), so
// any one frame can be remade alone and a sequence is the same on every run.
#include <cstdint>
#include <opencv2/core.hpp>

namespace candide {

struct Degradation {
  double noise_sigma = 0;         // Gaussian noise, grey levels (of 255), per channel
  double blur_sigma = 0;          // Gaussian blur, pixels
  double lighting_amplitude = 0;  // gain 1 + A·sin(2π f / P): A = 0.3 swings 0.7…1.3
  double lighting_period = 120;   // P, frames

  bool any() const { return noise_sigma > 0 || blur_sigma > 0 || lighting_amplitude > 0; }
};

// The gain of frame f: 1 at frame 0, so the first frame shows the photo's own brightness.
double lighting_gain(const Degradation& d, int frame);

// Degrades an 8-bit frame (grey or BGR) in place; values saturate at 0 and 255.
void degrade_frame(const Degradation& d, int frame, uint64_t seed, cv::Mat& image);

}  // namespace candide
