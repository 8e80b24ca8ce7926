// Window mode: the GUI in a GLFW window, GL through glad (never linking libGL), input from
// Dear ImGui's GLFW backend.
#include <glad/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "gui/gui_runners.h"
#include "gui/gui_style.h"
#include "gui/studio_app.h"
#include "render/glfw_context.h"

namespace candide::gui {

int run_window(std::unique_ptr<Session> session, cv::Size size) {
  GlfwContext gl(size, "Candide Studio", /*visible=*/true);
  glfwSwapInterval(1);
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed in code
  apply_studio_style();
  ImGui_ImplGlfw_InitForOpenGL(gl.window(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    StudioApp app(std::move(session), StudioOptions{});
    while (!glfwWindowShouldClose(gl.window()) && !app.wants_quit()) {
      // Idle politely, but keep drawing while a job runs so its progress shows.
      if (app.job_running()) glfwPollEvents();
      else glfwWaitEventsTimeout(0.25);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      app.frame();
      ImGui::Render();
      const cv::Size fb = gl.size();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fb.width, fb.height);
      glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      gl.swap_buffers();
    }
    app.shutdown();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace candide::gui
