#pragma once
// FaceRenderer: what a synthetic sequence needs from a renderer — the textured Candide mesh,
// its texture taken from one photo at that photo's fit, drawn with its vertices at new image
// points over a background. The engine holds no GL, so the sequence writer sees only this
// interface: the command line passes the GL scene renderer (OSMesa), tests may pass the CPU
// renderer below.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "candide/model/model.h"

namespace candide {

class FaceRenderer {
 public:
  virtual ~FaceRenderer() = default;
  // `out` becomes `background` (8-bit BGR) with the face drawn with vertex i at
  // target_points(:, i); `depth` per vertex, larger nearer the viewer, hides the far side.
  virtual void render(const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth, const cv::Mat& background,
                      cv::Mat& out) = 0;
  // What drew the frames, for the sequence's settings file.
  virtual std::string description() const = 0;
};

// The CPU z-buffer renderer of cpu_face_renderer.h behind the interface.
class CpuFaceRenderer final : public FaceRenderer {
 public:
  // `photo` (8-bit BGR) and where the mesh's vertices lie in it (2×n); both are kept.
  CpuFaceRenderer(const Model& model, cv::Mat photo, Eigen::Matrix2Xd photo_points);
  void render(const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth, const cv::Mat& background,
              cv::Mat& out) override;
  std::string description() const override;

 private:
  const Model* model_;
  cv::Mat photo_;
  Eigen::Matrix2Xd photo_points_;
};

}  // namespace candide
