#include "gui/script_host.h"

#include <filesystem>

#include "gui/studio_app.h"
#include "gui/viewport_panel.h"
#include "candide/io/atomic_file.h"
#include "candide/io/shape_sidecar.h"

namespace candide::gui {

namespace fs = std::filesystem;

bool StudioScriptHost::job_running() const { return app_.job_running(); }

int StudioScriptHost::job_frames_done() const { return app_.job_frames_done(); }

std::string StudioScriptHost::status_line() const { return app_.status_line(); }

std::optional<ImVec2> StudioScriptHost::vertex_on_screen(int vertex) const {
  const Session& s = app_.session();
  const ViewState& view = app_.view();
  const int f = s.current;
  if (!view.valid || !s.has_fit(f) || vertex < 0 || vertex >= s.model().vertex_count()) return std::nullopt;
  const Eigen::Matrix2Xd p = s.vertices(f);
  return view.transform.to_screen(p(0, vertex), p(1, vertex));
}

std::optional<ImVec2> StudioScriptHost::vertex_in_image(int vertex) const {
  const Session& s = app_.session();
  const int f = s.current;
  if (!s.has_fit(f) || vertex < 0 || vertex >= s.model().vertex_count()) return std::nullopt;
  const Eigen::Matrix2Xd p = s.vertices(f);
  return ImVec2(float(p(0, vertex)), float(p(1, vertex)));
}

std::optional<ImVec2> StudioScriptHost::image_to_screen(double x, double y) const {
  if (!app_.view().valid) return std::nullopt;
  return app_.view().transform.to_screen(x, y);
}

std::optional<ImVec2> StudioScriptHost::mesh_centre_on_screen() const {
  const MeshRing ring = mesh_ring(app_.view(), app_.session());
  if (!ring.valid) return std::nullopt;
  return ring.centre;
}

bool StudioScriptHost::view_settled() const {
  // Shown, and the decoder quiet, so what a screenshot holds does not depend on timing.
  return app_.view().shown_frame == app_.session().current && app_.session().cache().idle();
}

std::string StudioScriptHost::in_out_dir(const std::string& name) const {
  return fs::path(name).is_absolute() ? name : (fs::path(out_dir_) / name).string();
}

void StudioScriptHost::save_project_as(const std::string& name) {
  const std::string path = in_out_dir(name);
  app_.session().save(path);
  app_.set_status("Saved " + fs::path(path).filename().string() + ".");
}

void StudioScriptHost::save_status(const std::string& name) {
  write_file_atomically(in_out_dir(name), app_.status_line() + "\n");
}

void StudioScriptHost::export_frame_table(const std::string& name) {
  const Session& s = app_.session();
  FrameTable table;
  table.au_codes = s.basis().unit_codes();
  table.rows = s.frames();
  write_frame_table_with_shape(in_out_dir(name), table, s.basis());
}

std::vector<std::string> StudioScriptHost::take_screenshot_requests() {
  std::vector<std::string> out;
  out.swap(screenshots_);
  return out;
}

}  // namespace candide::gui
