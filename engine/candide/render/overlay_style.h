#pragma once
// How overlays look: colours by frame status and the sizes of lines and dots. One place, so
// the GUI, `candide render` and the goldens agree on what "propagated" looks like.
#include <opencv2/core.hpp>

#include "candide/io/frame_table.h"

namespace candide {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;  // each in [0, 1]
};

// key: green (the person's fit), adapted: sky blue, propagated: yellow, lost: red, none: grey.
Rgba status_colour(FrameStatus status);

struct WireStyle {
  float line_width = 1.0f;        // pixels, drawn as quads (no GL line width limits)
  float dot_radius = 1.5f;        // vertex dots; 0 draws none
  float highlight_radius = 3.5f;  // highlighted vertices
  Rgba highlight{1.0f, 0.3f, 1.0f, 1.0f};
  float onion_alpha = 0.35f;      // the neighbouring frame's fit, drawn faint
};

// Styles for panels: how an image's values map to grey/colour and what shows outside a mask.
struct ImageStyle {
  bool smooth = false;  // bilinear when scaled; the default shows pixels as blocks
  // Values lo..hi map to black..white (8-bit images: 0..255 by default; float: set them).
  float lo = 0, hi = 255;
  cv::Mat mask;  // optional 8-bit, same size: zero marks "no value" (outside the face)
  Rgba outside{0.12f, 0.12f, 0.12f, 1.0f};
};

// A style line width that suits an output size: 1 px up to 480 rows, then growing.
WireStyle wire_style_for(cv::Size output);

}  // namespace candide
