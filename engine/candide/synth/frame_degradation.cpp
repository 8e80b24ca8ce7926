#include "candide/synth/frame_degradation.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace candide {

double lighting_gain(const Degradation& d, int frame) {
  constexpr double kTwoPi = 6.283185307179586;
  return 1.0 + d.lighting_amplitude * std::sin(kTwoPi * frame / d.lighting_period);
}

void degrade_frame(const Degradation& d, int frame, uint64_t seed, cv::Mat& image) {
  if (!d.any()) return;
  CV_Assert(image.depth() == CV_8U);
  cv::Mat work;
  image.convertTo(work, CV_32F, lighting_gain(d, frame));
  if (d.blur_sigma > 0) cv::GaussianBlur(work, work, cv::Size(0, 0), d.blur_sigma);
  if (d.noise_sigma > 0) {
    // One generator per frame, its state mixed from the sequence seed and the frame number.
    cv::RNG rng((seed + 1) * 0x9E3779B97F4A7C15ull ^ (static_cast<uint64_t>(frame) + 1) * 0xC2B2AE3D27D4EB4Full);
    cv::Mat noise(work.size(), work.type());
    rng.fill(noise, cv::RNG::NORMAL, 0.0, d.noise_sigma);
    work += noise;
  }
  work.convertTo(image, image.type());  // rounds and saturates to 0…255
}

}  // namespace candide
