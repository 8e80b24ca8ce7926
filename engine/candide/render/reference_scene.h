#pragma once
// Reference scenes: fixed pictures built only from generated images and the model, never
// from decoded media, so the golden images, the window-versus-OSMesa check and the benchmark
// all draw exactly the same thing and depend on the renderer alone.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "candide/geometry/pose.h"
#include "candide/model/model.h"
#include "candide/render/scene_renderer.h"

namespace candide {

// A smooth colour gradient with a few flat shapes: edges to see a misplaced overlay against.
cv::Mat reference_background(cv::Size size);
// A colourful checker with a grid, for texturing: any stretch or seam in the warp shows.
cv::Mat reference_pattern(cv::Size size);

// The model (jaw dropped 0.3, mouth stretched 0.2) at a pose scaled to `size`, turned a bit.
Eigen::VectorXd reference_shape(const Model& model);
Pose reference_pose(cv::Size size);

// The wireframe overlay: background, an onion skin (propagated), the current fit (adapted)
// and three highlighted vertices. `shift` moves every point, to prove comparisons are sharp.
void draw_reference_overlay(SceneRenderer& renderer, const Model& model, cv::Size size,
                            Eigen::Vector2d shift = Eigen::Vector2d::Zero());
// The textured model: reference_pattern mapped by the frontal mean shape, drawn turned
// (30° yaw, −10° pitch, 5° roll) with the jaw open over the background.
void draw_reference_textured(SceneRenderer& renderer, const Model& model, cv::Size size);
// Panels: a 40×42 normalised texture (float, masked), its "reconstruction", the signed
// residual, the 8-bit mask, and a smooth-scaled colour thumbnail.
void draw_reference_panels(SceneRenderer& renderer, const Model& model, cv::Size size);

// The 40×42 mask of the frontal mean shape (255 inside the mesh), as the normalised image.
cv::Mat reference_texture_mask(const Model& model, cv::Size size = cv::Size(40, 42));

}  // namespace candide
