#pragma once
// Plays a GUI script in headless mode by feeding Dear ImGui synthetic input, one frame at a
// time, exactly as a person's mouse and keyboard would arrive (1.86's io.MousePos,
// io.MouseDown[], io.KeysDown[] with GLFW key codes). Steps:
//   {"key":"Right"} {"key":"Ctrl+S"}      press and release a key (modifiers with '+')
//   {"click":"Auto-fit"} {"click":[x,y]}  a widget by its label, or a screen point
//   {"drag":{"from":[x,y],"to":[x,y],"mod":"Shift"}}   screen coordinates
//   {"drag_vertex":{"vertex":7,"to":[x,y]}}            the target in image coordinates
//   {"move":[x,y]} {"scroll":1} {"frames":N} {"wait_job":true}
//   {"screenshot":"name"} {"save":"project.json"} {"export":"frames.csv"}
#include <imgui.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace candide::gui {

// What the player needs from the GUI it drives.
class ScriptHost {
 public:
  virtual ~ScriptHost() = default;
  virtual bool job_running() const = 0;
  virtual std::optional<ImVec2> vertex_on_screen(int vertex) const = 0;
  virtual std::optional<ImVec2> image_to_screen(double x, double y) const = 0;
  virtual void request_screenshot(const std::string& name) = 0;  // taken after this frame
  virtual void save_project_as(const std::string& name) = 0;
  virtual void export_frame_table(const std::string& name) = 0;  // the per-frame CSV
};

class ScriptPlayer {
 public:
  // Throws InputError for a script that is not {"steps":[…]} of known steps.
  ScriptPlayer(const nlohmann::json& script, const std::string& where);

  // Sets this frame's input; returns false once every step has been played.
  bool feed(ImGuiIO& io, ScriptHost& host);
  int step_index() const { return step_; }

 private:
  [[noreturn]] void fail(const std::string& why) const;
  void next_step();
  bool feed_key(ImGuiIO& io, const std::string& spec);
  bool feed_drag(ImGuiIO& io, ImVec2 from, ImVec2 to, const std::string& mod);

  std::vector<nlohmann::json> steps_;
  std::string where_;
  size_t step_ = 0;
  int phase_ = 0;   // frames spent on the current step
  int waited_ = 0;  // frames spent waiting for a widget to appear
  ImVec2 from_, to_;
  ImVec2 mouse_{-1, -1};
};

}  // namespace candide::gui
