#pragma once
// StudioApp: the annotation GUI, one Dear ImGui frame at a time. The same object runs in a
// GLFW window and headless on OSMesa (a ScriptPlayer driving it through the runner's
// script_host.h): the runners only differ in where input comes from and where the pixels go.
// The panels are drawn Dear ImGui's way, each a free function of its own state and the
// session in its own file (menu_bar.h, toolbar.h, viewport_panel.h, fit_panel.h,
// timeline_panel.h, frame_list_panel.h), returning what the person asked for as requests
// (requests.h), which apply() carries out in one place (apply_requests.cpp); so are the keys
// (shortcuts.h). The actions (auto-fit, propagate, undo, save) are in studio_actions.cpp. Each
// panel's state is its own struct (view_state.h, drag_state.h, texture_panel_state.h,
// file_state.h, autosave_state.h, run_state.h, timeline_panel.h, frame_time_stats.h).
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui/autosave_state.h"
#include "gui/drag_state.h"
#include "gui/export_dialog.h"
#include "gui/file_state.h"
#include "gui/frame_list_panel.h"
#include "gui/frame_time_stats.h"
#include "gui/run_comparison.h"
#include "gui/run_state.h"
#include "gui/requests.h"
#include "gui/session.h"
#include "gui/texture_panel_state.h"
#include "gui/timeline_panel.h"
#include "gui/view_scene.h"
#include "gui/view_state.h"
#include "candide/render/scene_renderer.h"

namespace candide::gui {

struct StudioOptions {
  bool headless = false;
  std::string out_dir;  // headless: screenshots, saved projects
  double autosave_seconds = 60;  // the autosave of unsaved work, this often
};

// The Train status line's warning for a model its key frames are too few for; empty if not.
std::string too_few_keys_warning(const TextureModel& texture);

class StudioApp {
 public:
  // Needs a current GL context (it creates the scene renderer).
  StudioApp(std::unique_ptr<Session> session, StudioOptions options);
  ~StudioApp();

  // Builds the whole UI for one frame, between ImGui::NewFrame and ImGui::Render. The frame
  // view's scene is drawn when the draw data is rendered (view_scene.h), so the app must
  // outlive that; leaves the default framebuffer bound.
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

  // What the runners and the headless script host (script_host.h) read and do.
  bool job_running() const { return jobs_.job != nullptr || export_.running(); }
  int job_frames_done() const { return jobs_.job ? jobs_.job->done() : -1; }  // -1 without a job
  const std::string& status_line() const { return status_; }
  void set_status(const std::string& text) { status_ = text; }
  Session& session() { return *session_; }
  const Session& session() const { return *session_; }
  // Where the view put the image last frame, and which frame's picture and mesh it drew
  // (the picture lags the current frame while decoding).
  const ViewState& view() const { return view_; }

 private:
  // The panels, each in its window, and what they asked for applied after each.
  void draw_panels();
  // What the panels asked for (requests.h), carried out in order (apply_requests.cpp).
  void apply(const Requests& requests);
  // A change of σ since sigma_before as one undo step, with the other key frames' re-fits.
  void push_sigma_step(const std::string& label, const Eigen::VectorXd& sigma_before);
  void jump_to_worst();  // "Jump to worst frame", and what it found
  void unpin(int vertex);  // of the current frame (a right click on it), saying so
  // actions
  void go_to(int frame);
  void auto_fit();
  void mark_key(bool key);  // K marks the frame key, Shift+K (or the button) unmarks it
  void start_propagation(bool forward);  // over the range the Adapter section sets
  void start_run(int from, int to);      // a propagation from `from`'s fit toward `to`
  // The frame list's actions on its selection, each one undo step (frame_list_actions.cpp).
  void accept_frames(const std::vector<int>& frames);  // key frames, as K makes them
  void delete_fits(const std::vector<int>& frames);
  void repropagate(const std::vector<int>& frames);    // from the first frame's fit to the last
  void adapt_frame();        // "Adapt this frame": the selected adapter on the current frame
  void check_frame();        // "Check this frame": the review distance of the current fit (C)
  void next_frame_to_review();  // the next flagged frame after the current one, wrapping round (R)
  void apply_review(const std::vector<FrameRecord>& results);  // a finished review job's distance
  void train_from_keys();    // "Train from accepted frames"
  void import_landmarks(const std::string& path);  // the current frame and σ from a .pts/.ljson (landmark_import.cpp)
  void fit_shape_from_key_frames();                // σ from every key frame at once (landmark_import.cpp)
  JobRequest job_request(JobKind kind) const;
  void poll_job();    // applies what the job handed back (job_results.cpp)
  void finish_job();  // the ended job's outcome and what follows from it
  // When a propagation ends: last_run_ from its step and the earlier fits' scores on its scale.
  void compare_with_earlier_fits();
  void undo();
  void redo();
  // The trained models beside the project (session_models.cpp).
  void keep_trained_models();
  void reopen_trained_models();
  // Saving (save_as.cpp). save(): to the project's file, or for a project never saved the
  // Save As prompt with its proposed place; true when it wrote. save_to(): writes there,
  // says where, and removes what the save supersedes beside it; false (and the reason in
  // the status line) when it could not be written.
  bool save();
  bool save_to(const std::string& path);
  bool first_save() const;  // the project's file does not exist yet
  void open_save_as();
  void draw_save_as();
  // Why `path` is not (yet) a place to save to: not a .json, or another file that exists
  // (the first time; `confirmed` then remembers it, so a second Save replaces it).
  std::optional<std::string> refuse_save_target(const std::string& path, std::string& confirmed) const;
  void autosave();  // to PROJECT.autosave.json, never over the project itself
  void maybe_autosave();
  void poll_autosave();  // reports what the writer's thread did
  void maybe_autosave_during_run();  // poll_job, while a propagation runs
  void set_fit(const Eigen::VectorXd& b);  // the person's fit on the current frame, no undo step
  // An undo step for the current frame's change since `before`, and for σ's since
  // *sigma_before when given; nothing when nothing changed.
  void push_step(const std::string& label, const FrameRecord& before, const Eigen::VectorXd* sigma_before = nullptr);
  // True (and the reason in the status line) when a run is in progress, so `action` cannot
  // start; the run's closing status names it again.
  bool refused_during_run(const char* action);
  int worst_frame() const;
  std::string describe_worst(int frame) const;  // which frame "Jump to worst frame" went to, and how bad

  std::unique_ptr<Session> session_;
  StudioOptions options_;
  std::unique_ptr<SceneRenderer> renderer_;
  ViewScene scene_;  // drawn when the frame's draw lists are rendered
  bool quit_ = false;
  bool show_help_ = false;

  ViewState view_;
  DragState drag_;  // one drag or slider edit is one undo step
  // The drag of `vertex` ended: its undo step (its frame, its pin, σ and the other key frames'
  // re-fits); nothing when the frame has no fit.
  void end_vertex_drag(int vertex);
  // After σ changed from old_basis' σ to the session's: every key frame but `except` gets the
  // pose and AUs that put its vertices back where the person approved them; the changes join
  // `step`.
  void refit_other_keys(const ShapeBasis& old_basis, int except, UndoStep& step);

  RunState jobs_;
  RunComparison last_run_;  // what the last propagation did to the frames fitted before it
  // Trained from accepted frames (null until then); jobs get their own copy.
  std::shared_ptr<const TrackingModels> trained_;
  TexturePanelState texture_;

  // files (session_files.cpp)
  // A media or project, opened and checked, then replacing this session (after the save
  // prompt when there is unsaved work); a file that does not open is refused with no prompt.
  void request_open(const std::string& path);
  void replace_session(std::unique_ptr<Session> s, const std::string& path);
  // Makes `s` the session: its project found (for a video) or named, the autosave offered.
  void adopt_session(std::unique_ptr<Session> s, const std::string& opened);
  std::string default_project_path(const std::string& media) const;
  void restore_autosave();
  bool has_unsaved_work() const;
  // The Unsaved changes prompt, before quitting or before replacing this session by `opened`.
  void open_save_prompt(bool quit, const std::string& open_path, std::unique_ptr<Session> opened);
  void finish_run_for_prompt();  // cancels a run, keeping what it fitted
  void draw_save_prompt();
  void poll_file_picker();
  FileState files_;
  ExportDialog export_;  // File → Export…
  AutosaveState autosave_;

  // The rows the toolbar took when last drawn: it wraps its groups of buttons in a narrow
  // window, and the layout gives it that height the next frame.
  int toolbar_rows_ = 1;
  TimelineState timeline_;
  FrameListState frame_list_;

  std::string status_;
  FrameTimeStats frame_time_;
};

}  // namespace candide::gui
