// The side panel's "Texture" section: the current fit's geometrically normalised texture
// x(b), its reconstruction x̂ by the texture model trained from accepted frames and the
// residual x − x̂ (Eq. 4 is its squared norm), scaled up with square pixels. Recomputed only
// when the frame, its fit or the model changes.
#include <cmath>
#include <cstdint>
#include <imgui.h>
#include <opencv2/imgproc.hpp>

#include "gui/session.h"
#include "gui/texture_panel_state.h"
#include "candide/texture/gray_image.h"
#include "candide/util/text.h"

namespace candide::gui {

namespace {
constexpr float kSpacing = 8.0f;
// Normalised textures have zero mean and unit variance: ±3.2σ spans black to white; the
// residual is shown twice as strong. Outside the face mask is the panel's dark grey.
cv::Mat to_grey8(const cv::Mat& values, const cv::Mat& mask, double gain) {
  cv::Mat out(values.size(), CV_8UC1);
  for (int y = 0; y < values.rows; ++y)
    for (int x = 0; x < values.cols; ++x) {
      const double v = 128.0 + gain * 40.0 * values.at<float>(y, x);
      out.at<uint8_t>(y, x) =
          mask.at<float>(y, x) > 0.5f ? static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))) : uint8_t(30);
    }
  // Three channels: a one-channel texture would show in ImGui as red.
  cv::Mat bgr;
  cv::cvtColor(out, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}
}  // namespace

void update_texture_panel(TexturePanelState& panel, const Session& session, FrameCache& frames,
                          const TrackingModels* trained) {
  const int f = session.current;
  if (!session.has_fit(f)) return;
  const FrameRecord& rec = session.record(f);
  const TrackingModels* models = trained;
  const bool changed = f != panel.frame || models != panel.models || panel.b.size() != rec.b.size() ||
                       panel.b != rec.b;
  if (changed) {
    panel.frame = f;
    panel.b = rec.b;
    panel.models = models;
    panel.ok = false;
    if (!panel.image) panel.image = std::make_unique<NormalizedImage>(session.model(), session.settings().texture);
    // The panel's own copy of the texture model, whose mode count and variance it shows
    // (reconstruct() writes no shared scratch, so sharing would be safe too).
    if (models) panel.texture_model = models->texture;
    const NormalizedImage& image = models ? models->image : *panel.image;
    const cv::Mat bgr = frames.peek(f);
    if (bgr.empty() && frames.pending(f)) panel.frame = -1;  // not decoded yet: try next frame
    Eigen::VectorXf x;
    if (!bgr.empty() && image.warp(to_gray(bgr), session.vertices(f), x)) {
      const cv::Mat mask = image.to_image(Eigen::VectorXf::Ones(x.size()));
      panel.textures[0].upload(to_grey8(image.to_image(x), mask, 1.0));
      if (models) {
        Eigen::VectorXf& xhat = panel.xhat;
        panel.texture_model.reconstruct(x, xhat);
        const Eigen::VectorXf r = x - xhat;
        panel.error = r.squaredNorm();
        panel.textures[1].upload(to_grey8(image.to_image(xhat), mask, 1.0));
        panel.textures[2].upload(to_grey8(image.to_image(r), mask, 2.0));
      }
      for (auto& t : panel.textures) t.set_smooth(false);
      panel.synth_source = to_grey8(image.to_image(models ? panel.xhat : x), mask, 1.0);
      panel.ok = true;
    }
  }
}

void draw_texture_panel(const TexturePanelState& panel, const Session& session, const TrackingModels* trained) {
  const int f = session.current;
  if (!session.has_fit(f)) return ImGui::TextDisabled("No fit on this frame.");
  const TrackingModels* models = trained;
  if (!panel.ok) return ImGui::TextDisabled("The fit samples no texture (off the image, or flat).");

  const cv::Size size = panel.textures[0].size();
  const float avail = ImGui::GetContentRegionAvail().x;
  const float scale = std::max(1.0f, std::floor((avail - 2 * kSpacing) / (3.0f * float(size.width))));
  const ImVec2 shown(float(size.width) * scale, float(size.height) * scale);
  const char* labels[] = {"x(b)", "recon.", "residual \u00d72"};
  const int panels = models ? 3 : 1;
  for (int i = 0; i < panels; ++i) {
    if (i > 0) ImGui::SameLine(0, kSpacing);
    ImGui::BeginGroup();
    ImGui::TextDisabled("%s", labels[i]);
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(panel.textures[i].id())), shown);
    ImGui::EndGroup();
  }
  if (models) {
    ImGui::TextDisabled("Eq. 4 here %.2f  ·  %s, %.1f%% variance", panel.error,
                        counted(panel.texture_model.mode_count(), "mode").c_str(), 100.0 * panel.texture_model.variance_kept());
  } else {
    ImGui::SameLine(0, kSpacing);
    ImGui::TextWrapped("The reconstruction and the residual need a texture model: mark good fits as key (K), then Train.");
  }
}

}  // namespace candide::gui
