#pragma once
// StudioApp: the annotation GUI, one Dear ImGui frame at a time. The same object runs in a
// GLFW window and headless on OSMesa (driven by a ScriptPlayer): the runners only differ in
// where input comes from and where the pixels go. Each panel is drawn by its own file:
// toolbar.cpp, viewport_panel.cpp, fit_panel.cpp, timeline_panel.cpp, help_overlay.cpp;
// keys are in shortcuts.cpp, actions (auto-fit, propagate, undo, save) in studio_actions.cpp.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui/autosave_writer.h"
#include "gui/file_picker.h"
#include "gui/background_job.h"
#include "gui/recent_files.h"
#include "gui/script_player.h"
#include "gui/session.h"
#include "gui/view_transform.h"
#include "candide/render/gl_texture.h"
#include "candide/render/scene_renderer.h"

namespace candide::gui {

struct StudioOptions {
  bool headless = false;
  std::string out_dir;  // headless: screenshots, saved projects
  double autosave_seconds = 60;  // the autosave of unsaved work, this often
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
  // Quit, unless there is unsaved work or a run: then the save prompt asks first (the
  // window's close button and File → Quit both come here).
  void request_quit();
  // True while the picture on screen is about to change without any input: a job runs, a
  // frame is being decoded, an autosave is being written.
  bool needs_redraw() const;
  // Seconds until a timer (the minute autosave) needs tick(); the idle window sleeps that long.
  double seconds_until_timer() const;
  void tick();  // the timers, without drawing
  // Called by the runner when the window closes: autosaves unsaved work.
  void shutdown();

  // ---- ScriptHost
  bool job_running() const override { return job_ != nullptr; }
  std::optional<ImVec2> vertex_on_screen(int vertex) const override;
  std::optional<ImVec2> vertex_in_image(int vertex) const override;
  std::optional<ImVec2> image_to_screen(double x, double y) const override;
  std::optional<ImVec2> mesh_centre_on_screen() const override;
  void request_screenshot(const std::string& name) override { screenshots_.push_back(name); }
  bool view_settled() const override;
  int job_frames_done() const override { return job_ ? job_->done() : -1; }
  void save_project_as(const std::string& name) override;
  void export_frame_table(const std::string& name) override;
  std::string status_line() const override { return status_; }
  // Screenshot names requested for the frame just drawn (the runner writes them).
  std::vector<std::string> take_screenshot_requests();

  Session& session() { return *session_; }
  // The frame whose picture the view drew last (it lags the current frame while decoding).
  int shown_frame() const { return shown_frame_; }
  int mesh_frame() const { return mesh_frame_; }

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
  void update_shown_picture();  // the picture (and so the mesh) the view shows this frame
  void render_scene(cv::Size view_size);
  void handle_view_mouse(bool active, bool activated, bool deactivated);
  // actions
  void go_to(int frame);
  void auto_fit();
  void mark_key(bool key);  // K marks the frame key, Shift+K (or the button) unmarks it
  void start_propagation(bool forward);
  void adapt_frame();        // "Adapt this frame": the selected adapter on the current frame
  void check_frame();        // "Check this frame": the review distance of the current fit (C)
  void next_frame_to_review();  // the next flagged frame after the current one, wrapping round (R)
  void apply_review(const std::vector<FrameRecord>& results);  // a finished review job's distance
  void train_from_keys();    // "Train from accepted frames"
  void export_pts();         // one .pts per fitted frame into pts_dir_
  void import_landmarks(const std::string& path);  // the current frame and σ from a .pts/.ljson (landmark_import.cpp)
  void fit_shape_from_key_frames();                // σ from every key frame at once (landmark_import.cpp)
  JobRequest job_request(JobKind kind) const;
  void poll_job();
  void undo();
  void redo();
  // The trained models beside the project (session_models.cpp).
  void keep_trained_models();
  void reopen_trained_models();
  bool save();  // false (and the reason in the status line) when the project could not be written
  void autosave();  // to PROJECT.autosave.json, never over the project itself
  void maybe_autosave();
  void poll_autosave();  // reports what the writer's thread did
  void maybe_autosave_during_run();  // poll_job, while a propagation runs
  void set_fit(const Eigen::VectorXd& b);  // the person's fit on the current frame, no undo step
  // An undo step for the current frame's change since `before`, and for σ's since
  // *sigma_before when given; nothing when nothing changed.
  void push_step(const std::string& label, const FrameRecord& before, const Eigen::VectorXd* sigma_before = nullptr);
  void set_status(const std::string& text) { status_ = text; }
  // True (and the reason in the status line) when a run is in progress, so `action` cannot
  // start; the run's closing status names it again.
  bool refused_during_run(const char* action);
  std::string refused_during_run_;
  int worst_frame() const;

  std::unique_ptr<Session> session_;
  StudioOptions options_;
  std::unique_ptr<SceneRenderer> renderer_;
  bool quit_ = false;

  // view
  ViewTransform view_;
  bool view_valid_ = false;
  cv::Mat shown_image_;  // the picture in the view: the current frame's once decoded
  int shown_frame_ = -1;
  int mesh_frame_ = -1;  // the frame whose mesh the view drew: shown_frame_'s, or none
  cv::Size view_size_;
  float zoom_factor_ = 1.0f;
  ImVec2 pan_{0, 0};
  bool show_mesh_ = true, show_vertices_ = true, show_onion_ = false, show_help_ = false, show_synth_ = false;

  // mouse editing: one drag is one undo step
  enum class Drag { none, vertex, move, scale, rotate, pan };
  Drag drag_ = Drag::none;
  Drag hovered_handle_ = Drag::none;  // rotate: the ring; scale: its square handle
  Eigen::Vector2d drag_centre_;       // image point a rotate/scale drag turns about
  // The rotate/scale ring around the current fit, in screen coordinates.
  struct MeshRing {
    bool valid = false;
    Eigen::Vector2d centre_image;
    ImVec2 centre, handle;
    float radius = 0;
  };
  MeshRing mesh_ring() const;
  int drag_vertex_ = -1, hovered_vertex_ = -1;
  int unpin_vertex_ = -1;  // the vertex a right press began on
  ImVec2 drag_start_mouse_, last_mouse_;
  Eigen::Vector2d grab_offset_;
  FrameRecord drag_before_;
  Eigen::VectorXd drag_start_b_;
  std::optional<ShapeBasis> drag_basis_;  // the basis (and σ) when a vertex drag began
  void end_vertex_drag();  // the drag's undo step: its frame, its pin, σ and the other key frames' re-fits
  // After σ changed from old_basis' σ to the session's: every key frame but `except` gets the
  // pose and AUs that put its vertices back where the person approved them; the changes join
  // `step`.
  void refit_other_keys(const ShapeBasis& old_basis, int except, UndoStep& step);
  FrameRecord slider_before_;
  Eigen::VectorXd sigma_before_;  // σ when a drag or shape-unit slider began
  bool shape_unlocked_ = false;   // vertex drags also solve the shape units

  // propagation
  std::unique_ptr<BackgroundJob> job_;
  UndoStep job_step_;
  std::map<int, size_t> job_change_of_frame_;
  int job_kept_earlier_ = 0;  // frames of the running propagation that kept an earlier run's better fit
  bool follow_ = true;
  // After a lost frame a propagation re-detects and resumes (as `candide track` does), unless
  // the person chose to stop there.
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
  // The synthesised face: the panel's x̂ (or x(b) untrained) as a picture in the normalised
  // frame, drawn onto the mesh at the frontal vertices' places. Valid for panel_frame_.
  cv::Mat synth_source_;
  Eigen::VectorXf xhat_;  // the panel's reconstruction
  void update_texture_panel();  // recomputes the panel's pictures when the fit changed

  // files (session_files.cpp)
  void open_path(const std::string& path);     // a media or project, replacing this session
  void request_open(const std::string& path);  // open_path, after the save prompt when needed
  // Makes `s` the session: its project found (for a video) or named, the autosave offered.
  void adopt_session(std::unique_ptr<Session> s, const std::string& opened);
  std::string default_project_path(const std::string& media) const;
  void restore_autosave();
  bool has_unsaved_work() const;
  void finish_run_for_prompt();  // cancels a run, keeping what it fitted
  void draw_save_prompt();
  struct SavePrompt {
    bool open = false;
    bool quit = false;      // else: open open_path
    std::string open_path;
    bool run_when_opened = false;  // keeps the run's line in place after the run ends
    std::string save_error;        // why the prompt's Save failed; the prompt stays open
  };
  SavePrompt prompt_;
  AutosaveWriter autosave_writer_;
  int session_began_with_ = 0;  // fitted frames when the session was opened (or restored)
  int autosave_frames_ = -1;    // fitted frames in the autosave on offer
  void poll_file_picker();
  RecentFiles recent_{RecentFiles::default_path()};
  FilePicker picker_;
  char path_field_[1024] = {};
  char pts_dir_[1024] = {};
  char landmarks_path_[1024] = {};
  std::chrono::steady_clock::time_point last_autosave_;
  std::chrono::steady_clock::duration last_autosave_took_{};
  bool offer_autosave_ = false;
  // A running propagation is autosaved every kRunAutosaveFrames frames it hands back, so a kill
  // loses at most that many; but never sooner than kRunAutosaveSpacing times the last autosave
  // took, so that a big project (a 1082-frame one took 0.15–0.2 s at load 10, fsync included)
  // costs the UI thread at most 1/kRunAutosaveSpacing of its time. The minute rule of
  // maybe_autosave() holds besides.
  static constexpr int kRunAutosaveFrames = 25;
  static constexpr int kRunAutosaveSpacing = 20;
  int run_frames_unsaved_ = 0;  // frames the running propagation handed back since the last autosave

  // The rows the toolbar took when last drawn: it wraps its groups of buttons in a narrow
  // window, and the layout gives it that height the next frame.
  int toolbar_rows_ = 1;

  // timeline
  int timeline_span_ = 0;   // frames shown; 0 until first drawn
  int timeline_first_ = 0;  // the first frame shown

  std::string status_;
  std::vector<std::string> screenshots_;

  // View → Frame time: what building each UI frame costs (panels, scene render), and the
  // interval between frames, over the last kFrameTimeWindow frames.
  static constexpr int kFrameTimeWindow = 120;
  bool show_frame_time_ = false;
  std::vector<double> frame_build_ms_, frame_interval_ms_;
  std::chrono::steady_clock::time_point last_frame_start_{};
  void note_frame_time(std::chrono::steady_clock::time_point start);
  std::string frame_time_text() const;
};

}  // namespace candide::gui
