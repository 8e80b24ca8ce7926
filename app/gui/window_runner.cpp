// Window mode: the GUI in a GLFW window, GL through glad (never linking libGL). Input goes
// through our own GLFW callbacks: the mouse, wheel and characters to Dear ImGui's GLFW
// backend, the keys through a KeyEventQueue (no tap is lost). The window draws only when
// something changed: it sleeps in glfwWaitEvents when idle, draws a few frames after each
// event (ImGui settles hover and popups over two or three), and at the display's rate while
// a job runs or a picture is being decoded, never faster, and one frame more after either ends.
#include <glad/gl.h>
#include <GLFW/glfw3.h>
#include <chrono>
#include <fstream>
#include <imgui.h>
#include <memory>
#include <imgui_impl_glfw.h>

#include "gui/gui_runners.h"
#include "gui/imgui_gl_renderer.h"
#include "gui/gui_style.h"
#include "gui/key_event_queue.h"
#include "gui/studio_app.h"
#include "candide/render/glfw_context.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace {

struct WindowInput {
  KeyEventQueue keys;
  int frames_to_draw = 3;  // after an event
};
WindowInput* input_of(GLFWwindow* w) { return static_cast<WindowInput*>(glfwGetWindowUserPointer(w)); }
void woke(GLFWwindow* w) { input_of(w)->frames_to_draw = 3; }

void install_callbacks(GLFWwindow* w) {
  glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int) {
    if (action != GLFW_REPEAT) input_of(win)->keys.key(key, action == GLFW_PRESS);
    woke(win);
  });
  glfwSetCharCallback(w, [](GLFWwindow* win, unsigned c) {
    ImGui_ImplGlfw_CharCallback(win, c);
    woke(win);
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(win, button, action, mods);
    woke(win);
  });
  glfwSetScrollCallback(w, [](GLFWwindow* win, double x, double y) {
    ImGui_ImplGlfw_ScrollCallback(win, x, y);
    woke(win);
  });
  glfwSetCursorPosCallback(w, [](GLFWwindow* win, double, double) { woke(win); });
  glfwSetCursorEnterCallback(w, [](GLFWwindow* win, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(win, entered);
    woke(win);
  });
  glfwSetWindowFocusCallback(w, [](GLFWwindow* win, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(win, focused);
    woke(win);
  });
  glfwSetWindowSizeCallback(w, [](GLFWwindow* win, int, int) { woke(win); });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow* win) { woke(win); });
}

// Frames per second the display shows (60 where the monitor does not say).
double display_rate() {
  const GLFWvidmode* mode = glfwGetPrimaryMonitor() ? glfwGetVideoMode(glfwGetPrimaryMonitor()) : nullptr;
  return mode && mode->refreshRate >= 20 ? mode->refreshRate : 60.0;
}

using Clock = std::chrono::steady_clock;

// ms: from the start of the UI frame to the draw calls issued and finished (glFinish, so
// llvmpipe's rasterising is counted); swap_ms: the buffer swap after it. Each row is
// flushed as it is drawn, so a measurement may end the process any way it likes.
std::ofstream open_frame_times(const std::string& path) {
  std::ofstream times;
  if (path.empty()) return times;
  times.open(path);
  if (!times) throw InputError("Cannot write the frame times to '" + path + "' (--frame-times).");
  times << "ui_frame,ms,swap_ms,job_running,current_frame" << std::endl;
  return times;
}

// Waits until the next UI frame: with frames to draw, no sooner than the display shows
// them; idle, asleep until an event, waking only for the minute autosave. False when it woke
// for the timer alone (ticked) and nothing needs drawing.
bool wait_for_frame(StudioApp& app, WindowInput& input, double frame_period, Clock::time_point last_start) {
  if (input.frames_to_draw > 0) {
    // No faster than the display shows frames (swap intervals are not kept under Xvfb or
    // by every driver): a faster loop during a run would only take the cores from the
    // run and from llvmpipe. Events that come meanwhile are queued, not lost.
    for (;;) {
      const double left = frame_period - std::chrono::duration<double>(Clock::now() - last_start).count();
      if (left <= 0) break;
      glfwWaitEventsTimeout(left);
    }
    glfwPollEvents();
    return true;
  }
  glfwWaitEventsTimeout(app.seconds_until_timer());
  if (input.frames_to_draw == 0 && !app.needs_redraw()) {
    app.tick();
    return false;
  }
  return true;
}

// One UI frame built and drawn into the window (finished before the clock stops when
// `finish`, so the frame times count the rasterising); returns when its draw calls are issued,
// before the swap.
void draw_frame(StudioApp& app, WindowInput& input, const GlfwContext& gl, ImGuiGlRenderer& renderer, bool finish) {
  input.keys.apply(ImGui::GetIO());
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  app.frame();
  ImGui::Render();
  const cv::Size fb = gl.size();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb.width, fb.height);
  clear_to_window_background();
  renderer.render(ImGui::GetDrawData());
  if (finish) glFinish();
}

// The window's loop until the app quits: each turn waits for the next frame and draws it.
void run_frames(StudioApp& app, WindowInput& input, GlfwContext& gl, ImGuiGlRenderer& renderer, std::ofstream& times) {
  int drawn = 0;
  const double frame_period = 1.0 / display_rate();
  auto last_start = Clock::now() - std::chrono::seconds(1);
  while (!app.wants_quit()) {
    if (glfwWindowShouldClose(gl.window())) {
      // The close button asks like File → Quit does.
      glfwSetWindowShouldClose(gl.window(), GLFW_FALSE);
      app.request_quit();
      input.frames_to_draw = 3;
    }
    // Two while busy, so that one more frame is drawn after the app stops being busy: a job
    // ends part-way through a frame (an export is collected after the status line has been
    // drawn), and the frame that collected it still shows it running.
    if (app.needs_redraw() || !input.keys.empty()) input.frames_to_draw = std::max(input.frames_to_draw, 2);
    if (!wait_for_frame(app, input, frame_period, last_start)) continue;
    --input.frames_to_draw;
    const auto t0 = Clock::now();
    last_start = t0;
    draw_frame(app, input, gl, renderer, times.is_open());
    const auto t1 = Clock::now();
    gl.swap_buffers();
    if (times.is_open()) {
      const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
      times << drawn++ << "," << ms(t1 - t0) << "," << ms(Clock::now() - t1) << "," << (app.job_running() ? 1 : 0)
            << "," << app.session().current << std::endl;
    }
  }
}

}  // namespace

int run_window(std::unique_ptr<Session> session, cv::Size size, double autosave_seconds,
               const std::string& frame_times_path) {
  GlfwContext gl(size, "Candide Studio", /*visible=*/true);
  glfwSwapInterval(1);
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed in code
  apply_studio_style();
  WindowInput input;
  glfwSetWindowUserPointer(gl.window(), &input);
  ImGui_ImplGlfw_InitForOpenGL(gl.window(), /*install_callbacks=*/false);
  install_callbacks(gl.window());
  auto imgui_renderer = std::make_unique<ImGuiGlRenderer>();
  std::ofstream times = open_frame_times(frame_times_path);
  {
    StudioApp app(std::move(session), StudioOptions{false, {}, autosave_seconds});
    run_frames(app, input, gl, *imgui_renderer, times);
    app.shutdown();
  }
  imgui_renderer.reset();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace candide::gui
