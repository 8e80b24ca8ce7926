// A GLFW window under Xvfb renders the same pixels as OSMesa: the GUI shows what the headless
// renders and the goldens show. The test starts its own Xvfb on a free display and stops it at
// the end. Xvfb missing is a failure, not a skip: CI installs the Debian package xvfb.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "candide/render/glfw_context.h"
#include "candide/render/image_compare.h"
#include "candide/render/osmesa_context.h"
#include "candide/render/reference_scene.h"
#include "test_support.h"

namespace candide {
namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

// One Xvfb server for the test's lifetime. -displayfd makes Xvfb write its display number
// once it accepts connections, so there is no sleeping and guessing.
class XvfbServer {
 public:
  explicit XvfbServer(const std::string& log_path) {
    for (int n = 90; n < 200 && pid_ < 0; ++n) {
      const std::string num = std::to_string(n);
      if (std::filesystem::exists("/tmp/.X11-unix/X" + num) || std::filesystem::exists("/tmp/.X" + num + "-lock"))
        continue;  // taken by another server (or a crashed one's leftovers)
      start(n, log_path);
    }
  }
  ~XvfbServer() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  bool running() const { return pid_ > 0; }
  std::string display() const { return ":" + std::to_string(display_); }

 private:
  void start(int n, const std::string& log_path) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    const pid_t child = ::fork();
    if (child == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlive a crashed test
      ::close(fds[0]);
      const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (log >= 0) ::dup2(log, 1), ::dup2(log, 2);
      const std::string display = ":" + std::to_string(n), fd = std::to_string(fds[1]);
      ::execlp("Xvfb", "Xvfb", display.c_str(), "-screen", "0", "640x480x24", "-nolisten", "tcp", "-displayfd",
               fd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    if (child < 0) return ::close(fds[0]), void();
    // Ready when the number arrives; EOF means it exited (display taken after all, say).
    std::string got;
    pollfd p{fds[0], POLLIN, 0};
    char buf[16];
    while (got.find('\n') == std::string::npos && ::poll(&p, 1, 15000) > 0) {
      const ssize_t k = ::read(fds[0], buf, sizeof buf);
      if (k <= 0) break;
      got.append(buf, static_cast<size_t>(k));
    }
    ::close(fds[0]);
    if (got.find('\n') == std::string::npos) {
      ::kill(child, SIGTERM);
      ::waitpid(child, nullptr, 0);
      return;
    }
    pid_ = child;
    display_ = std::stoi(got);
  }

  pid_t pid_ = -1;
  int display_ = -1;
};

struct Pictures {
  cv::Mat overlay, textured, panels;
  std::string renderer;
};

Pictures draw_all(GlContext& context) {
  context.make_current();
  SceneRenderer r(test::real_model());
  const cv::Size size(320, 240);
  Pictures p;
  p.renderer = context.describe();
  draw_reference_overlay(r, test::real_model(), size);
  p.overlay = r.read_back();
  draw_reference_textured(r, test::real_model(), size);
  p.textured = r.read_back();
  draw_reference_panels(r, test::real_model(), size);
  p.panels = r.read_back();
  return p;
}

TEST(RenderXvfb, GlfwWindowMatchesOsmesa) {
  ASSERT_TRUE(on_path("Xvfb")) << "Xvfb is not installed (Debian package xvfb): this test needs it and CI has it.";
  pin_deterministic_gl_driver();
  const std::string dir = test::temp_dir("xvfb");
  Pictures window;
  {
    XvfbServer server(dir + "/xvfb.log");
    ASSERT_TRUE(server.running()) << "Xvfb did not start on any display :90…:199; see " << dir << "/xvfb.log";
    const char* old = std::getenv("DISPLAY");
    const std::string saved = old ? old : "";
    setenv("DISPLAY", server.display().c_str(), 1);
    try {
      GlfwContext glfw(cv::Size(640, 480), "candide render test", false);
      window = draw_all(glfw);
    } catch (const RenderError& e) {
      ADD_FAILURE() << e.what();
    }
    old ? setenv("DISPLAY", saved.c_str(), 1) : unsetenv("DISPLAY");
  }  // the window is gone and GLFW terminated before the server stops
  if (window.overlay.empty()) return;

  OsmesaContext osmesa(cv::Size(1, 1));
  const Pictures headless = draw_all(osmesa);
  EXPECT_NE(window.renderer.find("llvmpipe"), std::string::npos) << window.renderer;
  EXPECT_NE(headless.renderer.find("llvmpipe"), std::string::npos) << headless.renderer;
  const std::pair<const char*, std::pair<cv::Mat, cv::Mat>> pairs[] = {
      {"overlay", {window.overlay, headless.overlay}},
      {"textured", {window.textured, headless.textured}},
      {"panels", {window.panels, headless.panels}}};
  for (const auto& [name, images] : pairs) {
    const ImageDifference d = compare_images(images.first, images.second);
    if (d.max != 0) {
      cv::imwrite(dir + "/" + name + "_glfw.png", images.first);
      cv::imwrite(dir + "/" + name + "_osmesa.png", images.second);
    }
    EXPECT_EQ(d.max, 0) << name << ": GLFW under Xvfb and OSMesa differ in " << d.differing_pixels
                        << " pixels (mean " << d.mean << "); pictures in " << dir;
  }
}

}  // namespace
}  // namespace candide
