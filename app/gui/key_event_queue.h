#pragma once
// GLFW's key events, queued and handed to Dear ImGui at most one transition per key per UI
// frame. Dear ImGui 1.86 reads keys as a state (io.KeysDown[]) once a frame, without the
// input queue 1.87 added, so a key pressed and released between two frames — a quick tap,
// or a frame slowed by llvmpipe — was never seen down: a first Ctrl+S did nothing. Here the
// release waits for the next frame, and events stay in their order (Ctrl, S, S up, Ctrl up:
// the first frame sees Ctrl and S down together). A frame also never shows a key going down
// with modifiers that changed after it: people (and xdotool) often let go of Ctrl before the
// letter (Ctrl, B, Ctrl up, B up), and a frame that took B down and Ctrl up together read as
// a bare B, so the Ctrl+B was lost.
#include <deque>
#include <imgui.h>

namespace candide::gui {

class KeyEventQueue {
 public:
  void key(int glfw_key, bool down);  // GLFW_PRESS → down; GLFW_REPEAT is not a transition
  // Applies the events this frame may take to io.KeysDown[] and the modifier flags (from
  // the modifier keys held, as 1.86's GLFW backend does); the rest wait for later frames.
  // A frame takes events in order and stops before a key's second transition, and before a
  // modifier's transition once another key has gone down in it.
  void apply(ImGuiIO& io);
  bool empty() const { return events_.empty(); }

 private:
  struct Event {
    int key;
    bool down;
  };
  std::deque<Event> events_;
};

}  // namespace candide::gui
