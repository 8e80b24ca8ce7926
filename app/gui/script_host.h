#pragma once
// The headless runner's side of a GUI script: what the ScriptPlayer asks of the GUI it drives
// (where a vertex is on screen, whether a job runs, a save or an export into the run's
// folder, a screenshot after this frame), answered from StudioApp's public face. The app is
// not a script host: scripts are the runner's, the app only draws and acts.
#include <string>
#include <vector>

#include "gui/script_player.h"

namespace candide::gui {

class StudioApp;

class StudioScriptHost final : public ScriptHost {
 public:
  // `out_dir`: where relative names (saves, exports, the status file) go.
  StudioScriptHost(StudioApp& app, std::string out_dir) : app_(app), out_dir_(std::move(out_dir)) {}

  bool job_running() const override;
  std::optional<ImVec2> vertex_on_screen(int vertex) const override;
  std::optional<ImVec2> vertex_in_image(int vertex) const override;
  std::optional<ImVec2> image_to_screen(double x, double y) const override;
  std::optional<ImVec2> mesh_centre_on_screen() const override;
  bool view_settled() const override;
  int job_frames_done() const override;
  void request_screenshot(const std::string& name) override { screenshots_.push_back(name); }
  void save_project_as(const std::string& name) override;
  void export_frame_table(const std::string& name) override;
  std::string status_line() const override;
  void save_status(const std::string& name) override;

  // Screenshot names requested for the frame just drawn (the runner writes them).
  std::vector<std::string> take_screenshot_requests();

 private:
  std::string in_out_dir(const std::string& name) const;  // an absolute name stays as it is

  StudioApp& app_;
  std::string out_dir_;
  std::vector<std::string> screenshots_;
};

}  // namespace candide::gui
