#pragma once
// The geometrically normalised image (paper §2.2; engine/README.md, "The normalised texture"). The
// destination geometry is the standard shape ḡ projected frontally into a W×H image; every pixel
// inside the mesh gets its triangle and barycentric weights once, at construction. A warp is then,
// per pixel, q = w0·p_a + w1·p_b + w2·p_c on the current projected vertices plus a bilinear sample
// — no per-triangle affine warps, no seams.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "candide/model/model.h"
#include "candide/texture/warp_kernels.h"

namespace candide {

struct TextureSettings {
  int width = 40;   // the paper's 40×42
  int height = 42;
  // Zero mean and unit variance over the mask: makes e(b) robust to global lighting.
  bool photometric_normalization = true;
};

class NormalizedImage {
 public:
  NormalizedImage(const Model& model, TextureSettings settings = {});

  const TextureSettings& settings() const { return settings_; }
  int pixel_count() const { return static_cast<int>(pixels_.size()); }  // pixels in the mask

  // Samples the texture x (pixel_count floats) from an 8-bit grey image for the projected
  // vertices `landmarks` (2×n). Applies photometric normalisation when the settings ask.
  // Returns false when the sampled texture is flat (no variance: nothing to compare, e.g.
  // a black frame); x is then all zeros.
  bool warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const;
  bool warp(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, Eigen::VectorXf& x) const;

  // Raw warp without normalisation (for display of the actual intensities).
  void sample(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, float* x) const;

  // Σs, Σs² and Σs·ref over the raw samples s, without storing them: enough for the
  // distance of the normalised texture to a reference (Eq. 7) in one pass.
  struct SampleSums {
    double sum = 0, sum_sq = 0, dot = 0;
  };
  SampleSums sample_sums(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks, const float* reference) const;

  // A W×H CV_32F image of a texture vector, 0 outside the mask (for panels and PNGs).
  cv::Mat to_image(const Eigen::VectorXf& x) const;

  // Destination coordinates (pixel centre) of mask pixel k, and of vertex i in the frontal
  // standard shape.
  cv::Point pixel(int k) const { return {pixels_[k].x, pixels_[k].y}; }
  const Eigen::Matrix2Xd& frontal_vertices() const { return frontal_; }

  // The instruction set the warp runs with: by default the fastest this CPU has (AVX2, else
  // SSE2). Every choice gives the same floats bit for bit; tests and benchmarks pin one
  // to compare them. Throws std::invalid_argument when `isa` is not available here.
  void use_isa(WarpIsa isa);
  WarpIsa isa() const { return isa_; }

 private:
  struct Pixel {
    int x, y;
    int a, b, c;           // vertex indices of the covering triangle
    float wa, wb, wc;      // barycentric weights
  };
  WarpSource source_of(const cv::Mat& gray, const Eigen::Matrix2Xd& landmarks) const;

  TextureSettings settings_;
  std::vector<Pixel> pixels_;  // grouped by triangle, in raster order within each
  WarpTable table_;            // the same pixels as runs, for the kernels (warp_kernels.h)
  WarpIsa isa_ = best_warp_isa();
  Eigen::Matrix2Xd frontal_;
};

}  // namespace candide
