#pragma once
// Plays a GUI script in headless mode by feeding Dear ImGui synthetic input, one frame at a
// time, exactly as a person's mouse and keyboard would arrive (1.86's io.MousePos,
// io.MouseDown[], io.KeysDown[] with GLFW key codes). Steps:
//   {"key":"Right"} {"key":"Ctrl+S"}      press and release a key (modifiers with '+')
//   {"tap":"Ctrl+S"}                     press and release within one frame, through the
//                                        window's key queue (key_event_queue.h)
//   {"expect_status":"text"}             fails the script unless the status bar holds text
//   {"expect_shown":"label"} {"expect_hidden":"label"}  fails the script unless the widget
//                                        so labelled was (or was not) in sight last frame
//   {"hurried_tap":"Ctrl+B"}             Ctrl down one frame; then B down, Ctrl up and B up
//                                        within the next (xdotool's order)
//   {"right_click":[x,y]} {"right_click":{"vertex":7}}  a right click, at a point or a vertex
//   {"click":"Auto-fit"} {"click":[x,y]}  a widget by its label, or a screen point
//   {"drag":{"from":[x,y],"to":[x,y],"mod":"Shift"}}   screen coordinates
//   {"drag":{"from":"scale handle","by":[dx,dy]}}      from a named widget, by an offset
//   {"drag_vertex":{"vertex":7,"to":[x,y]}}            the target in image coordinates
//   {"drag_vertex":{"vertex":7,"by":[dx,dy]}}          or an offset from the vertex, in image pixels
//   {"drag_mesh":{"from":[dx,dy],"to":[dx,dy],"mod":"Ctrl"}}  screen offsets from the mesh centre
//   {"ctrl_click":"rotation z"}          a click with Ctrl held (a slider then takes typing)
//   {"shift_click":"frames: row 5"}      a click with Shift held (extends a selection)
//   {"type":"0.35"}                      characters into the focused text field
//   {"move":[x,y]} {"scroll":1} {"frames":N} {"wait_job":true}
//   {"wait_done":N}                      until the running job has finished N frames
//   {"screenshot":"name"} {"save":"project.json"} {"export":"frames.csv"}
//   {"save_status":"status.txt"}         what the status bar says now, into a file (for a
//                                        test to check its figures against the files)
//   {"expect_quit":true}                 the last step only: fails unless the session quits
//                                        within a few frames (a quit before a script's last
//                                        step fails the run: headless_runner.cpp)
// A screenshot waits (a few frames at most) until the view shows the current frame's
// picture, since frames are decoded in the background.
#include <imgui.h>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gui/key_event_queue.h"

namespace candide::gui {

// What the player needs from the GUI it drives.
class ScriptHost {
 public:
  virtual ~ScriptHost() = default;
  virtual bool job_running() const = 0;
  virtual std::optional<ImVec2> vertex_on_screen(int vertex) const = 0;
  virtual std::optional<ImVec2> vertex_in_image(int vertex) const = 0;  // image pixels
  virtual std::optional<ImVec2> image_to_screen(double x, double y) const = 0;
  virtual std::optional<ImVec2> mesh_centre_on_screen() const = 0;
  virtual bool view_settled() const = 0;     // the view shows the current frame's picture
  virtual int job_frames_done() const = 0;   // the running job's finished frames, -1 without one
  virtual void request_screenshot(const std::string& name) = 0;  // taken after this frame
  virtual void save_project_as(const std::string& name) = 0;
  virtual void export_frame_table(const std::string& name) = 0;  // the per-frame CSV
  virtual std::string status_line() const = 0;  // what the status bar says now
  virtual void save_status(const std::string& name) = 0;  // status_line() into a file
};

class ScriptPlayer {
 public:
  // Throws InputError for a script that is not {"steps":[…]} of known steps, or whose
  // counts are out of bounds (a wait past the longest allowed, a vertex the model lacks:
  // `vertex_count` is the model's, -1 when unknown), before any step is played.
  ScriptPlayer(const nlohmann::json& script, const std::string& where, int vertex_count = -1);

  // Sets this frame's input; returns false once every step has been played.
  bool feed(ImGuiIO& io, ScriptHost& host, KeyEventQueue& keys);
  // Whether the session may quit now: every step played, or the one left is expect_quit.
  bool may_quit() const;
  // The first step not yet played, as "step N {…}" (and how many follow it).
  std::string first_unplayed() const;

 private:
  // How a step's frame went: going (one more frame of it), waiting (for a widget or the
  // decoder: the frame does not count toward the step), done (this frame was its last), or
  // at_once (done without taking a frame: the next step plays in this one).
  enum class Played { going, waiting, done, at_once };
  // One step's input this frame: its name ("click"), its argument, and where it goes.
  struct StepInput {
    const std::string& name;
    const nlohmann::json& arg;
    ImGuiIO& io;
    ScriptHost& host;
    KeyEventQueue& keys;
  };
  using StepPlayer = Played (ScriptPlayer::*)(const StepInput&);
  // Each known step's player, by the step's name (the constructor refuses any other name).
  static const std::map<std::string, StepPlayer>& step_players();
  Played play_key(const StepInput& in);  // key, tap, hurried_tap
  Played play_click(const StepInput& in);  // click, ctrl_click, shift_click
  Played play_right_click(const StepInput& in);
  Played play_type(const StepInput& in);
  Played play_drag(const StepInput& in);
  Played play_drag_vertex(const StepInput& in);
  Played play_drag_mesh(const StepInput& in);
  Played play_move(const StepInput& in);
  Played play_scroll(const StepInput& in);
  Played play_frames(const StepInput& in);
  Played play_wait_job(const StepInput& in);
  Played play_wait_done(const StepInput& in);
  Played play_expect_status(const StepInput& in);
  Played play_expect_widget(const StepInput& in);  // expect_shown, expect_hidden
  Played play_expect_quit(const StepInput& in);
  Played play_screenshot(const StepInput& in);
  Played play_save(const StepInput& in);
  Played play_export(const StepInput& in);
  Played play_save_status(const StepInput& in);

  [[noreturn]] void fail(const std::string& why) const;
  void next_step();
  // modifiers_up_first: a hurried tap lets go of Ctrl/Shift/Alt before the key.
  bool feed_key(ImGuiIO& io, const std::string& spec, KeyEventQueue* tap, bool modifiers_up_first = false);
  bool feed_right_click(ImGuiIO& io, ImVec2 at);
  bool feed_drag(ImGuiIO& io, ImVec2 from, ImVec2 to, const std::string& mod);
  bool feed_click(ImGuiIO& io, const nlohmann::json& target, bool ctrl, bool shift = false);

  std::vector<nlohmann::json> steps_;
  std::string where_;
  size_t step_ = 0;
  int phase_ = 0;   // frames spent on the current step
  int waited_ = 0;  // frames spent waiting for a widget to appear
  ImVec2 from_, to_;
  ImVec2 mouse_{-1, -1};
};

}  // namespace candide::gui
