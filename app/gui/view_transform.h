#pragma once
// Image pixels ↔ screen pixels for the frame view (zoom and pan). Image points follow
// OpenCV's convention (integer values at pixel centres); the screen is ImGui's, in edge
// coordinates. The scene is rendered at the view's own size, so lines stay one screen pixel
// thin at any zoom instead of being scaled up with the picture.
#include <Eigen/Core>
#include <imgui.h>
#include <opencv2/core.hpp>

namespace candide::gui {

struct ViewTransform {
  ImVec2 origin;      // the view's top-left corner on the screen
  ImVec2 offset;      // where the image's top-left edge lies inside the view
  float zoom = 1.0f;  // screen pixels per image pixel

  ImVec2 to_screen(double x, double y) const {
    return ImVec2(origin.x + offset.x + float((x + 0.5) * zoom), origin.y + offset.y + float((y + 0.5) * zoom));
  }
  Eigen::Vector2d to_image(ImVec2 s) const {
    return {(s.x - origin.x - offset.x) / zoom - 0.5, (s.y - origin.y - offset.y) / zoom - 0.5};
  }
  // Points in the view's render target (pixel-centre convention, view-local).
  Eigen::Matrix2Xd to_view_pixels(const Eigen::Matrix2Xd& p) const {
    Eigen::Matrix2Xd q(2, p.cols());
    q.row(0) = ((p.row(0).array() + 0.5) * zoom + offset.x - 0.5).matrix();
    q.row(1) = ((p.row(1).array() + 0.5) * zoom + offset.y - 0.5).matrix();
    return q;
  }
  // The image's rectangle inside the view (edge coordinates).
  cv::Rect2f image_rect(cv::Size image) const {
    return {offset.x, offset.y, image.width * zoom, image.height * zoom};
  }
};

// The transform that fits `image` into a view of `view` size, centred, scaled by
// `zoom_factor` (1 = fit) and moved by `pan` (screen pixels).
ViewTransform fit_view(ImVec2 origin, ImVec2 view, cv::Size image, float zoom_factor, ImVec2 pan);

}  // namespace candide::gui
