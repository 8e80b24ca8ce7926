#pragma once
// StudioApp: the annotation GUI, one Dear ImGui frame at a time. The same object runs in a
// GLFW window and headless on OSMesa (driven by a ScriptPlayer): the runners only differ in
// where input comes from and where the pixels go. Each panel is drawn by its own file:
// toolbar.cpp, viewport_panel.cpp, fit_panel.cpp, timeline_panel.cpp, help_overlay.cpp;
// keys are in shortcuts.cpp, actions (auto-fit, propagate, undo, save) in studio_actions.cpp.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "gui/propagation_job.h"
#include "gui/script_player.h"
#include "gui/session.h"
#include "gui/view_transform.h"
#include "render/gl_texture.h"
#include "render/scene_renderer.h"

namespace candide::gui {

struct StudioOptions {
  bool headless = false;
  std::string out_dir;  // headless: screenshots, saved projects
};

class StudioApp : public ScriptHost {
 public:
  // Needs a current GL context (it creates the scene renderer).
  StudioApp(std::unique_ptr<Session> session, StudioOptions options);
  ~StudioApp() override;

  // Builds the whole UI for one frame, between ImGui::NewFrame and ImGui::Render. May draw
  // the scene into its off-screen target; leaves the default framebuffer bound.
  void frame();
  bool wants_quit() const { return quit_; }
  // Called by the runner when the window closes: autosaves unsaved work.
  void shutdown();

  // ---- ScriptHost
  bool job_running() const override { return job_ != nullptr; }
  std::optional<ImVec2> vertex_on_screen(int vertex) const override;
  std::optional<ImVec2> image_to_screen(double x, double y) const override;
  void request_screenshot(const std::string& name) override { screenshots_.push_back(name); }
  void save_project_as(const std::string& name) override;
  void export_frame_table(const std::string& name) override;
  // Screenshot names requested for the frame just drawn (the runner writes them).
  std::vector<std::string> take_screenshot_requests();

  Session& session() { return *session_; }

 private:
  // panels
  void draw_menu_bar();
  void draw_toolbar();
  void draw_viewport();
  void draw_fit_panel();
  void draw_texture_panel();
  void draw_timeline();
  void draw_status_bar();
  void draw_help_overlay();
  void draw_autosave_offer();
  void handle_shortcuts();
  // viewport parts
  void render_scene(cv::Size view_size);
  void handle_view_mouse(bool active, bool activated, bool deactivated);
  // actions
  void go_to(int frame);
  void auto_fit();
  void toggle_key();
  void start_propagation(bool forward);
  void adapt_frame();        // "Adapt this frame": the selected adapter on the current frame
  void train_from_keys();    // "Train from accepted frames"
  void export_pts();         // one .pts per fitted frame into pts_dir_
  PropagationRequest job_request(JobKind kind) const;
  void poll_job();
  void undo();
  void redo();
  void save();
  void autosave();  // to PROJECT.autosave.json, never over the project itself
  void maybe_autosave();
  void set_fit(const Eigen::VectorXd& b);  // the person's fit on the current frame, no undo step
  void push_step(const std::string& label, const FrameRecord& before);
  void set_status(const std::string& text) { status_ = text; }
  int worst_frame() const;

  std::unique_ptr<Session> session_;
  StudioOptions options_;
  std::unique_ptr<SceneRenderer> renderer_;
  bool quit_ = false;

  // view
  ViewTransform view_;
  bool view_valid_ = false;
  cv::Size view_size_;
  float zoom_factor_ = 1.0f;
  ImVec2 pan_{0, 0};
  bool show_mesh_ = true, show_vertices_ = true, show_onion_ = false, show_help_ = false;

  // mouse editing: one drag is one undo step
  enum class Drag { none, vertex, move, scale, rotate, pan };
  Drag drag_ = Drag::none;
  int drag_vertex_ = -1, hovered_vertex_ = -1;
  ImVec2 drag_start_mouse_, last_mouse_;
  Eigen::Vector2d grab_offset_;
  FrameRecord drag_before_;
  Eigen::VectorXd drag_start_b_;
  Eigen::Matrix2Xd drag_targets_;
  FrameRecord slider_before_;

  // propagation
  std::unique_ptr<PropagationJob> job_;
  UndoStep job_step_;
  std::map<int, size_t> job_change_of_frame_;
  int propagate_frames_ = 50;
  int range_mode_ = 0;  // 0: N frames, 1: to the next key frame (or the end)
  bool follow_ = true;
  // Trained from accepted frames (null until then); jobs get their own copy.
  std::shared_ptr<const TrackingModels> trained_;

  // the Texture panel: x(b), x̂ and the residual of the current fit, redrawn when it changes
  std::unique_ptr<NormalizedImage> panel_image_;
  GlTexture panel_texture_[3];
  int panel_frame_ = -1;
  Eigen::VectorXd panel_b_;
  const TrackingModels* panel_models_ = nullptr;
  TextureModel panel_texture_model_;
  double panel_error_ = 0;
  bool panel_ok_ = false;

  // files
  char path_field_[1024] = {};
  char pts_dir_[1024] = {};
  std::chrono::steady_clock::time_point last_autosave_;
  bool offer_autosave_ = false;

  // timeline
  int timeline_span_ = 0;   // frames shown; 0 until first drawn
  int timeline_first_ = 0;  // the first frame shown

  std::string status_;
  std::vector<std::string> screenshots_;
};

}  // namespace candide::gui
