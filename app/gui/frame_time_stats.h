#pragma once
// View → Frame time: what building each UI frame costs (panels, scene render), and the
// interval between frames, over the last kWindow frames.
#include <chrono>
#include <string>
#include <vector>

namespace candide::gui {

class FrameTimeStats {
 public:
  static constexpr size_t kWindow = 120;
  bool shown = false;  // the status bar shows the figures instead of the status line

  // Called at the end of a frame that began at `start`.
  void note(std::chrono::steady_clock::time_point start);
  // "UI frame: build … ms (max …), interval … ms (max …), last N frames"
  std::string text() const;

 private:
  std::vector<double> build_ms_, interval_ms_;
  std::chrono::steady_clock::time_point last_start_{};
};

}  // namespace candide::gui
