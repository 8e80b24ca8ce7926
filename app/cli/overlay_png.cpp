// The fitted wireframe over an image, drawn headless by the scene renderer on OSMesa.

#include "cli/commands.h"
#include "candide/io/image_file.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/scene_renderer.h"
#include "candide/util/input_error.h"

namespace candide::cli {

void write_overlay_png(const std::string& path, const cv::Mat& bgr, const Model& model, const Eigen::Matrix2Xd& points) {
  OsmesaContext context(bgr.size());
  context.make_current();
  SceneRenderer renderer(model);
  renderer.begin_frame(bgr.size());
  renderer.draw_frame(bgr);
  renderer.draw_wireframe(points, FrameStatus::adapted);
  write_image_file(path, renderer.read_back(), "the overlay");
}

}  // namespace candide::cli
