#include "candide/synth/face_renderer.h"

#include "candide/synth/cpu_face_renderer.h"

namespace candide {

CpuFaceRenderer::CpuFaceRenderer(const Model& model, cv::Mat photo, Eigen::Matrix2Xd photo_points)
    : model_(&model), photo_(std::move(photo)), photo_points_(std::move(photo_points)) {
  CV_Assert(photo_.type() == CV_8UC3 && photo_points_.cols() == model.vertex_count());
}

void CpuFaceRenderer::render(const Eigen::Matrix2Xd& target_points, const Eigen::VectorXd& depth,
                             const cv::Mat& background, cv::Mat& out) {
  CV_Assert(background.type() == CV_8UC3);
  background.copyTo(out);
  render_textured_mesh(*model_, photo_, photo_points_, target_points, depth, out);
}

std::string CpuFaceRenderer::description() const {
  return "CPU z-buffer rasteriser (engine/candide/synth/cpu_face_renderer), back faces culled";
}

}  // namespace candide
