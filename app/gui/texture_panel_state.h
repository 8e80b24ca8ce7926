#pragma once
// The side panel's "Texture" section (texture_panel.cpp): the current fit's normalised
// texture x(b), its reconstruction x̂ and the residual, as GL textures, recomputed only when
// the frame, its fit or the trained model changes. The viewport's "Synthesised face" draws
// the same x̂ (synth_source) onto the mesh.
#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>

#include "candide/render/gl_texture.h"
#include "candide/texture/normalized_image.h"
#include "candide/texture/texture_model.h"
#include "candide/track/tracking_models.h"

namespace candide::gui {

class FrameCache;
class Session;

struct TexturePanelState {
  std::unique_ptr<NormalizedImage> image;  // the template's warp, before a model is trained
  GlTexture textures[3];                   // x(b), x̂, residual
  int frame = -1;                          // the frame the pictures are of
  Eigen::VectorXd b;                       // and its fit
  const TrackingModels* models = nullptr;  // and the model
  TextureModel texture_model;              // the panel's own copy, whose modes and variance it shows
  double error = 0;                        // Eq. 4 for this fit
  bool ok = false;                         // the fit sampled a texture
  // The synthesised face: x̂ (or x(b) untrained) as a picture in the normalised frame, drawn
  // onto the mesh at the frontal vertices' places. Valid for `frame`.
  cv::Mat synth_source;
  Eigen::VectorXf xhat;

  // True when the pictures are of frame f with fit b.
  bool shows(int f, const Eigen::VectorXd& fit) const { return ok && frame == f && b == fit && !synth_source.empty(); }
  void forget() { image.reset(), frame = -1; }
};

// Recomputes the pictures when the current frame, its fit or `trained` changed. The session
// is only read; `frames` is its decoder's cache (session.cache()), which peeking at a frame
// not decoded yet queues for decoding, as the view does.
void update_texture_panel(TexturePanelState& panel, const Session& session, FrameCache& frames,
                          const TrackingModels* trained);
// The section's body (the pictures and the model's figures).
void draw_texture_panel(const TexturePanelState& panel, const Session& session, const TrackingModels* trained);

}  // namespace candide::gui
