// The outside program of the package test: reads the Candide-3 file named on the command
// line through the installed engine, projects its mean shape with a known pose, and asks the
// installed renderer for an embedded shader (built with USES_RENDER) — so the engine's link
// closure (OpenCV, dlib) is exercised alone, and then with the renderer's (glad, GLFW).
#include <cmath>
#include <cstdio>

#include "candide/geometry/projection.h"
#include "candide/io/wfm_reader.h"
#ifdef USES_RENDER
#include "candide/render/shader_source.h"
#endif
#include "candide/util/input_error.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: uses_candide MODEL.wfm\n");
    return 2;
  }
  try {
    const candide::Model model = candide::read_model_file(argv[1]);
    candide::Pose pose;
    pose.tx = 100;
    pose.ty = 50;
    pose.scale = 10;
    const Eigen::Matrix2Xd uv = candide::project(pose, model.mean);
    // The vertex farthest to the side, projected: the caller checks it with its own arithmetic.
    int side = 0;
    for (int i = 0; i < model.vertex_count(); ++i)
      if (std::abs(model.vertex(i).x()) > std::abs(model.vertex(side).x())) side = i;
    std::printf("vertices %d\nprojected %.6f %.6f\nfrom %.6f %.6f\n", model.vertex_count(), uv(0, side),
                uv(1, side), model.vertex(side).x(), model.vertex(side).y());
#ifdef USES_RENDER
    std::printf("shader %s\n", candide::embedded_shader("wire.vert") ? "embedded" : "missing");
#endif
  } catch (const candide::InputError& e) {
    std::fprintf(stderr, "uses_candide: %s\n", e.what());
    return 1;
  }
  return 0;
}
