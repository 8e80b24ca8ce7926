#include "candide/render/overlay_style.h"

#include <algorithm>

namespace candide {

Rgba status_colour(FrameStatus status) {
  switch (status) {
    case FrameStatus::key: return {0.25f, 1.0f, 0.35f, 1.0f};
    case FrameStatus::adapted: return {0.3f, 0.75f, 1.0f, 1.0f};
    case FrameStatus::propagated: return {1.0f, 0.85f, 0.2f, 1.0f};
    case FrameStatus::lost: return {1.0f, 0.25f, 0.2f, 1.0f};
    case FrameStatus::redetected: return {0.85f, 0.4f, 1.0f, 1.0f};  // violet: a restart after a lost span
    case FrameStatus::none: break;
  }
  return {0.7f, 0.7f, 0.7f, 1.0f};
}

WireStyle wire_style_for(cv::Size output) {
  WireStyle style;
  const float k = std::max(1.0f, std::min(output.width, output.height) / 480.0f);
  style.line_width *= k;
  style.dot_radius *= k;
  style.highlight_radius *= k;
  return style;
}

}  // namespace candide
