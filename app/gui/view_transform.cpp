#include "gui/view_transform.h"

#include <algorithm>

namespace candide::gui {

ViewTransform fit_view(ImVec2 origin, ImVec2 view, cv::Size image, float zoom_factor, ImVec2 pan) {
  ViewTransform t;
  t.origin = origin;
  const float fit = std::min(view.x / float(std::max(1, image.width)), view.y / float(std::max(1, image.height)));
  t.zoom = fit * zoom_factor;
  // Whole pixels for the offset, so the frame's pixels land on screen pixels the same way
  // every run and in every back-end.
  t.offset = ImVec2(float(int(0.5f * (view.x - image.width * t.zoom) + pan.x)),
                    float(int(0.5f * (view.y - image.height * t.zoom) + pan.y)));
  return t;
}

}  // namespace candide::gui
