#pragma once
// The frame view's state: where the image lies on the screen (zoom, pan), which picture and
// which frame's mesh it drew last, and what it draws (the View toggles). Read by the
// viewport, the side panel's View section and the View menu; the scene renderer draws from it.
#include <imgui.h>
#include <opencv2/core.hpp>

#include "gui/view_transform.h"

namespace candide::gui {

struct ViewState {
  ViewTransform transform;  // image ↔ screen, set each frame from the view's size, zoom and pan
  bool valid = false;       // false until the view was drawn once
  cv::Size size;            // the view's size in pixels
  float zoom_factor = 1.0f;  // 1 = the image fits the view
  ImVec2 pan{0, 0};          // screen pixels
  // The picture in the view: the current frame's once decoded, until then the last one shown.
  cv::Mat shown_image;
  int shown_frame = -1;
  int mesh_frame = -1;  // the frame whose mesh the view drew: shown_frame's, or none (-1)
  // Changes whenever shown_image becomes another picture, so the view uploads a picture to
  // GL once, not at every UI frame it is drawn in (view_scene.h).
  long picture_serial = 0;
  bool show_mesh = true, show_vertices = true, show_onion = false, show_synth = false;

  void reset_zoom() { zoom_factor = 1, pan = ImVec2(0, 0); }
  // Forgets the picture (another media was opened).
  void forget_picture() { shown_image.release(), shown_frame = -1, ++picture_serial; }
};

}  // namespace candide::gui
