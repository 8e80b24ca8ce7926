#include "gui/key_event_queue.h"

#include <GLFW/glfw3.h>
#include <set>

namespace candide::gui {

void KeyEventQueue::key(int glfw_key, bool down) {
  if (glfw_key < 0 || glfw_key >= IM_ARRAYSIZE(ImGuiIO{}.KeysDown)) return;
  events_.push_back({glfw_key, down});
}

namespace {

bool is_modifier(int key) {
  switch (key) {
    case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL: case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT:
    case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT: case GLFW_KEY_LEFT_SUPER: case GLFW_KEY_RIGHT_SUPER:
      return true;
    default:
      return false;
  }
}

}  // namespace

void KeyEventQueue::apply(ImGuiIO& io) {
  std::set<int> moved;  // keys that changed this frame
  bool key_went_down = false;  // a key other than a modifier was pressed this frame
  while (!events_.empty()) {
    const Event e = events_.front();
    if (io.KeysDown[e.key] == e.down) {  // no change (e.g. a press while held): drop it
      events_.pop_front();
      continue;
    }
    if (moved.count(e.key)) break;  // its second transition, and all after it, wait a frame
    // The modifiers a pressed key is read with are those held when it went down.
    if (key_went_down && is_modifier(e.key)) break;
    io.KeysDown[e.key] = e.down;
    moved.insert(e.key);
    key_went_down |= e.down && !is_modifier(e.key);
    events_.pop_front();
  }
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
}

}  // namespace candide::gui
