// Headless mode: the real GUI on OSMesa (llvmpipe, one thread, so pictures repeat run after
// run), with input from a ScriptPlayer. Time is simulated (a fixed 1/60 s per frame) so
// ImGui's behaviour does not depend on how fast the machine is; the frame times logged are
// the real wall-clock cost of each UI frame.
#include <glad/gl.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <imgui.h>
#include <memory>
#include <opencv2/core.hpp>

#include "gui/gui_runners.h"
#include "gui/imgui_gl_renderer.h"
#include "gui/script_host.h"
#include "gui/gui_style.h"
#include "gui/studio_app.h"
#include "candide/io/atomic_file.h"
#include "candide/io/image_file.h"
#include "candide/io/output_guard.h"
#include "candide/render/osmesa_context.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

namespace {

nlohmann::json read_script(const std::string& script_path) {
  const std::string script_text = read_text_file(script_path, "script");
  try {
    return nlohmann::json::parse(script_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("The script '" + script_path + "' is not valid JSON (byte " + std::to_string(e.byte) + ").");
  } catch (const nlohmann::json::exception&) {  // e.g. a number beyond a double (1e999)
    throw InputError("The script '" + script_path + "' holds a value JSON cannot represent.");
  }
}

// One row of frame_times.csv: what one UI frame cost and what it showed.
struct UiFrameRow {
  int index;
  double ms;
  bool job;
  int frame;
  int shown;
  int mesh;
};

void write_frame_times(const std::string& out_dir, const std::vector<UiFrameRow>& rows) {
  std::ofstream log(fs::path(out_dir) / "frame_times.csv");
  // shown_frame: the frame whose picture the view drew (it lags current_frame while decoding);
  // mesh_frame: the frame whose mesh it drew on that picture (-1: none).
  log << "ui_frame,ms,job_running,current_frame,shown_frame,mesh_frame\n";
  for (const UiFrameRow& r : rows)
    log << r.index << "," << r.ms << "," << (r.job ? 1 : 0) << "," << r.frame << "," << r.shown << "," << r.mesh << "\n";
}

// The screenshots the script asked for after this frame, as PNGs in out_dir.
void write_screenshots(StudioScriptHost& host, OsmesaContext& gl, const std::string& out_dir) {
  for (const std::string& name : host.take_screenshot_requests()) {
    const std::string path = (fs::path(out_dir) / (name + ".png")).string();
    // ImGui draws the GL way up (row 0 at the bottom); the PNG wants the top row first.
    cv::Mat shot;
    cv::flip(gl.read_buffer(), shot, 0);
    write_image_file(path, shot, "the screenshot");
  }
}

// The session played by the script, one UI frame a row; returns why the run fails (the
// session quit with steps unplayed), empty when it does not.
std::string play(std::unique_ptr<Session> session, ScriptPlayer& player, const std::string& script_path,
                 const std::string& out_dir, double autosave_seconds, cv::Size size, OsmesaContext& gl,
                 ImGuiGlRenderer& imgui_renderer, std::vector<UiFrameRow>& rows) {
  StudioApp app(std::move(session), StudioOptions{true, out_dir, autosave_seconds});
  StudioScriptHost host(app, out_dir);  // what the script reads of the app and asks of it
  KeyEventQueue keys;  // a script's "tap" goes through it, as a window's keys do
  std::string quit_early;
  bool more = true;
  // Two frames after the last step, so its effect is drawn and any last request served.
  for (int index = 0, tail = 2; more || tail-- > 0; ++index) {
    const auto t0 = std::chrono::steady_clock::now();
    more = player.feed(ImGui::GetIO(), host, keys);
    if (!keys.empty()) keys.apply(ImGui::GetIO());
    ImGui::NewFrame();
    app.frame();
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, size.width, size.height);
    clear_to_window_background();
    imgui_renderer.render(ImGui::GetDrawData());
    glFinish();
    rows.push_back({index, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
                    app.job_running(), app.session().current, app.view().shown_frame, app.view().mesh_frame});
    write_screenshots(host, gl, out_dir);
    if (app.wants_quit()) {
      // File → Quit (after the save prompt, if it asked). A script ends by playing all its
      // steps or by a quit at its last step; a quit before that would skip the checks left.
      if (!player.may_quit())
        quit_early = "The script '" + script_path + "' ended early: the session quit at UI frame " +
                     std::to_string(index) + " (video frame " + std::to_string(app.session().current) + ") with " +
                     player.first_unplayed() + " unplayed.";
      break;
    }
    if (index > 2000000) throw InputError("The script '" + script_path + "' did not finish.");
  }
  app.shutdown();
  return quit_early;
}

}  // namespace

int run_headless(std::unique_ptr<Session> session, const std::string& script_path, const std::string& out_dir,
                 cv::Size size, double autosave_seconds) {
  ScriptPlayer player(read_script(script_path), script_path, session->model().vertex_count());
  check_output(out_dir, {}, "--out", OutputKind::folder);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError("Cannot create the folder '" + out_dir + "' (--out): " + ec.message() + ".");

  pin_deterministic_gl_driver();
  OsmesaContext gl(size);
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is code; nothing to remember between runs
  io.DisplaySize = ImVec2(float(size.width), float(size.height));
  io.DeltaTime = 1.0f / 60.0f;
  map_glfw_keys();
  apply_studio_style();
  auto imgui_renderer = std::make_unique<ImGuiGlRenderer>();
  std::vector<UiFrameRow> rows;
  const std::string quit_early =
      play(std::move(session), player, script_path, out_dir, autosave_seconds, size, gl, *imgui_renderer, rows);
  imgui_renderer.reset();
  ImGui::DestroyContext();
  write_frame_times(out_dir, rows);
  if (!quit_early.empty()) throw InputError(quit_early);  // after the log, which shows where
  return 0;
}

}  // namespace candide::gui
