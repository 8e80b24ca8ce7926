#pragma once
// Feature points of the face tracked from one frame to the next (paper §5.2's first step):
// Shi–Tomasi corners inside the projected mesh of the previous fit, pyramidal Lucas–Kanade
// into the current frame, and a forward–backward check (track back and require the return
// to land near the start), which drops points lost to occlusion or to the silhouette.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "candide/model/model.h"

namespace candide {

struct FeatureSettings {
  int max_features = 100;
  double quality = 0.01;        // Shi–Tomasi: fraction of the strongest corner's response
  double min_distance_px = 4;   // between corners, so they spread over the face
  double mask_erosion_px = 2;   // keep corners off the silhouette, where background mixes in
  int window_px = 11;           // Lucas–Kanade window (odd)
  int pyramid_levels = 2;       // with an 11-px window: motion up to ~20 px a frame
  double forward_backward_px = 1.0;
  // Track within the mesh's bounding box grown by this fraction, not the whole frame: the
  // pyramids then cost a fraction of a full 720×576 frame's.
  double search_margin = 0.3;
  // Corners are detected on the mesh's box halved (pyrDown) until its longer side is at
  // most this: the Shi–Tomasi response costs ~15 ns a pixel here, and a large face needs
  // no more pixels to find 100 well-spread corners. Lucas–Kanade then tracks them at full
  // resolution.
  int detection_size_px = 160;
};

struct TrackedFeatures {
  std::vector<Eigen::Vector2d> previous, current;  // matched pairs, in frame pixels
  int detected = 0;                                // corners before tracking
};

// Keeps its scratch images between calls (one tracker per thread), so that a sequence's
// frames allocate little.
class FeatureTracker {
 public:
  explicit FeatureTracker(FeatureSettings settings = {}) : settings_(settings) {}
  const FeatureSettings& settings() const { return settings_; }

  // `projected`: the previous fit's vertices in `previous` (2×n); `triangles`: the indices
  // of the triangles of `model` that face the viewer (the mask is their filled union).
  // Frames are 8-bit grey of one size; otherwise, or with no corners, nothing is returned.
  TrackedFeatures track(const cv::Mat& previous, const cv::Mat& current, const Model& model,
                        const Eigen::Matrix2Xd& projected, const std::vector<int>& triangles);

 private:
  FeatureSettings settings_;
  cv::Mat detect_, mask_, half_;
  std::vector<cv::Mat> pyr0_, pyr1_;
};

}  // namespace candide
