#include "gui/script_player.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <map>

#include "gui/widget_registry.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace {
// Frames a drag takes from press to release: enough intermediate positions that the GUI's
// drag handling sees a motion, not a jump.
constexpr int kDragMoves = 8;
// A wait for a background job gives up after this many frames (minutes of headless time).
constexpr int kMaxWaitFrames = 60000;
// A screenshot waits at most this many frames for the current frame to be decoded.
constexpr int kMaxDecodeWaitFrames = 600;
// expect_quit gives the session this many frames to quit (a prompt closing, the last
// autosave): a quit that a click asked for comes within a frame or two.
constexpr int kMaxQuitWaitFrames = 120;

int key_code(const std::string& name) {
  static const std::map<std::string, int> named = {
      {"Left", GLFW_KEY_LEFT},     {"Right", GLFW_KEY_RIGHT},   {"Up", GLFW_KEY_UP},
      {"Down", GLFW_KEY_DOWN},     {"Home", GLFW_KEY_HOME},     {"End", GLFW_KEY_END},
      {"Escape", GLFW_KEY_ESCAPE}, {"Esc", GLFW_KEY_ESCAPE},    {"Enter", GLFW_KEY_ENTER},
      {"Space", GLFW_KEY_SPACE},   {"Tab", GLFW_KEY_TAB},       {"Delete", GLFW_KEY_DELETE},
      {"Backspace", GLFW_KEY_BACKSPACE}, {"PageUp", GLFW_KEY_PAGE_UP}, {"PageDown", GLFW_KEY_PAGE_DOWN},
      {"/", GLFW_KEY_SLASH},       {"?", GLFW_KEY_SLASH}};
  if (auto it = named.find(name); it != named.end()) return it->second;
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'F' && std::all_of(name.begin() + 1, name.end(), ::isdigit)) {
    const int n = std::stoi(name.substr(1));
    if (n >= 1 && n <= 12) return GLFW_KEY_F1 + n - 1;
  }
  if (name.size() == 1 && std::isalnum(static_cast<unsigned char>(name[0])))
    return std::toupper(static_cast<unsigned char>(name[0]));  // GLFW letter and digit codes are ASCII
  return -1;
}

ImVec2 point(const nlohmann::json& j) {
  return ImVec2(j.at(0).get<float>(), j.at(1).get<float>());
}

// Whether the step takes hold of the mesh: a vertex or mesh drag, a right click on a vertex,
// a drag from a named handle.
bool grabs_mesh(const nlohmann::json& s) {
  return s.contains("drag_vertex") || s.contains("drag_mesh") ||
         (s.contains("right_click") && s.at("right_click").is_object()) ||
         (s.contains("drag") && s.at("drag").is_object() && s.at("drag").contains("from") &&
          s.at("drag").at("from").is_string());
}
}  // namespace

ScriptPlayer::ScriptPlayer(const nlohmann::json& script, const std::string& where, int vertex_count) : where_(where) {
  if (!script.is_object() || !script.contains("steps") || !script.at("steps").is_array())
    throw InputError("The script '" + where + "' must be a JSON object with a \"steps\" array.");
  for (const auto& s : script.at("steps")) {
    const bool ok = s.is_object() && s.size() == 1 && step_players().count(s.begin().key());
    if (!ok)
      throw InputError("The script '" + where + "' has a step " + s.dump() + " that is not one known step.");
    // Counts are checked here, not when the step is reached minutes into the run.
    auto bounded = [&](const nlohmann::json& v, long lo, long hi, const std::string& what) {
      if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        throw InputError("The script '" + where + "' has a step " + s.dump() + " whose " + what + " is not a whole number from " +
                         std::to_string(lo) + " to " + std::to_string(hi) + ".");
    };
    if (s.contains("frames")) bounded(s.at("frames"), 0, kMaxWaitFrames, "frame count");
    if (s.contains("wait_done")) bounded(s.at("wait_done"), 0, kMaxWaitFrames, "frame count");
    if (s.contains("drag_vertex") && s.at("drag_vertex").is_object() && s.at("drag_vertex").contains("vertex"))
      bounded(s.at("drag_vertex").at("vertex"), 0, vertex_count > 0 ? vertex_count - 1 : 1L << 30,
              "vertex (the model has " + std::to_string(vertex_count) + " vertices)");
    steps_.push_back(s);
  }
  for (size_t i = 0; i + 1 < steps_.size(); ++i)
    if (steps_[i].contains("expect_quit"))
      throw InputError("The script '" + where + "' has expect_quit as step " + std::to_string(i + 1) +
                       ", but a session that quits plays no later step: it must be the last.");
}

bool ScriptPlayer::may_quit() const {
  return step_ >= steps_.size() || (step_ + 1 == steps_.size() && steps_[step_].contains("expect_quit"));
}

std::string ScriptPlayer::first_unplayed() const {
  if (step_ >= steps_.size()) return "no step";
  const size_t after = steps_.size() - step_ - 1;
  return "step " + std::to_string(step_ + 1) + " " + steps_[step_].dump() +
         (after ? " and " + std::to_string(after) + " after it" : "");
}

void ScriptPlayer::fail(const std::string& why) const {
  throw InputError("Script '" + where_ + "' step " + std::to_string(step_ + 1) + " " + steps_[step_].dump() + ": " +
                   why + ".");
}

void ScriptPlayer::next_step() {
  ++step_;
  phase_ = 0;
  waited_ = 0;
}

bool ScriptPlayer::feed_key(ImGuiIO& io, const std::string& spec, KeyEventQueue* tap, bool modifiers_up_first) {
  // "Ctrl+Shift+B": modifiers, then the key.
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t plus = spec.find('+', start + 1);  // a lone "+" key would start at 0
    parts.push_back(spec.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  const std::string key = parts.back();
  const int code = key_code(key);
  if (code < 0) fail("'" + key + "' is not a key name this player knows");
  bool ctrl = false, shift = key == "?", alt = false;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i] == "Ctrl") ctrl = true;
    else if (parts[i] == "Shift") shift = true;
    else if (parts[i] == "Alt") alt = true;
    else fail("'" + parts[i] + "' is not a modifier (Ctrl, Shift, Alt)");
  }
  if (tap) {
    // Press and release within this one frame, through the window's key queue.
    const int mods[] = {ctrl ? GLFW_KEY_LEFT_CONTROL : -1, shift ? GLFW_KEY_LEFT_SHIFT : -1, alt ? GLFW_KEY_LEFT_ALT : -1};
    // A hurried tap, as xdotool sends one: the modifiers go down while the window is still
    // in one frame, then the key down, the modifiers up and the key up arrive together.
    if (modifiers_up_first) {
      if (phase_ == 0) {
        for (int m : mods)
          if (m >= 0) tap->key(m, true);
        return false;
      }
      tap->key(code, true);
      for (int m : mods)
        if (m >= 0) tap->key(m, false);
      tap->key(code, false);
      return true;
    }
    for (int m : mods)
      if (m >= 0) tap->key(m, true);
    tap->key(code, true);
    tap->key(code, false);
    for (int m : mods)
      if (m >= 0) tap->key(m, false);
    return true;
  }
  if (phase_ == 0) {
    io.KeyCtrl = ctrl, io.KeyShift = shift, io.KeyAlt = alt;
    io.KeysDown[code] = true;
    if (key == "?") io.AddInputCharacter('?');
    return false;
  }
  io.KeysDown[code] = false;
  io.KeyCtrl = io.KeyShift = io.KeyAlt = false;
  return true;
}

bool ScriptPlayer::feed_drag(ImGuiIO& io, ImVec2 from, ImVec2 to, const std::string& mod) {
  io.KeyShift = mod == "Shift";
  io.KeyCtrl = mod == "Ctrl";
  if (phase_ == 0) {
    mouse_ = from;
  } else if (phase_ == 1) {
    io.MouseDown[0] = true;
  } else if (phase_ <= 1 + kDragMoves) {
    const float t = float(phase_ - 1) / kDragMoves;
    mouse_ = ImVec2(from.x + t * (to.x - from.x), from.y + t * (to.y - from.y));
  } else {
    io.MouseDown[0] = false;
    io.KeyShift = io.KeyCtrl = false;
    return true;
  }
  return false;
}

bool ScriptPlayer::feed_click(ImGuiIO& io, const nlohmann::json& c, bool ctrl, bool shift) {
  if (phase_ == 0) {
    if (c.is_string()) {
      // The label may appear a frame or two later (after a popup opens): wait a little.
      auto at = widgets().centre(c.get<std::string>());
      if (!at) {
        if (++waited_ > 30) fail("no widget labelled '" + c.get<std::string>() + "' is on screen");
        return false;
      }
      mouse_ = *at;
    } else {
      mouse_ = point(c);
    }
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
  } else if (phase_ == 1) {
    io.MouseDown[0] = true;
  } else {
    io.MouseDown[0] = false;
    io.KeyCtrl = false;
    io.KeyShift = false;
    return true;
  }
  ++phase_;
  return false;
}

bool ScriptPlayer::feed_right_click(ImGuiIO& io, ImVec2 at) {
  if (phase_ == 0) mouse_ = at;
  else if (phase_ == 1) io.MouseDown[1] = true;
  else {
    io.MouseDown[1] = false;
    return true;
  }
  return false;
}

bool ScriptPlayer::feed(ImGuiIO& io, ScriptHost& host, KeyEventQueue& keys) {
  while (step_ < steps_.size()) {
    const nlohmann::json& s = steps_[step_];
    // A step that grabs the mesh starts once the current frame's picture (and so its mesh)
    // is in view, as a person waits for it; the view never offers one frame's mesh on
    // another's picture.
    if (grabs_mesh(s) && phase_ == 0 && !host.view_settled()) {
      if (++waited_ > kMaxDecodeWaitFrames) fail("the current frame was not decoded in time");
      break;
    }
    Played played = Played::going;
    try {
      const StepInput in{s.begin().key(), s.begin().value(), io, host, keys};
      played = (this->*step_players().at(in.name))(in);
    } catch (const nlohmann::json::exception&) {
      fail("its arguments have the wrong form");
    }
    if (played == Played::at_once) {
      next_step();
      continue;  // costs no frame
    }
    // A finished step still ends this frame, so a release is seen before the next press.
    if (played == Played::done) next_step();
    else if (played == Played::going) ++phase_;
    break;
  }
  io.MousePos = mouse_;
  return step_ < steps_.size();
}

const std::map<std::string, ScriptPlayer::StepPlayer>& ScriptPlayer::step_players() {
  static const std::map<std::string, StepPlayer> players = {
      {"key", &ScriptPlayer::play_key},           {"tap", &ScriptPlayer::play_key},
      {"hurried_tap", &ScriptPlayer::play_key},   {"click", &ScriptPlayer::play_click},
      {"ctrl_click", &ScriptPlayer::play_click},  {"shift_click", &ScriptPlayer::play_click},
      {"right_click", &ScriptPlayer::play_right_click}, {"type", &ScriptPlayer::play_type},
      {"drag", &ScriptPlayer::play_drag},         {"drag_vertex", &ScriptPlayer::play_drag_vertex},
      {"drag_mesh", &ScriptPlayer::play_drag_mesh}, {"move", &ScriptPlayer::play_move},
      {"scroll", &ScriptPlayer::play_scroll},     {"frames", &ScriptPlayer::play_frames},
      {"wait_job", &ScriptPlayer::play_wait_job}, {"wait_done", &ScriptPlayer::play_wait_done},
      {"expect_status", &ScriptPlayer::play_expect_status}, {"expect_shown", &ScriptPlayer::play_expect_widget},
      {"expect_hidden", &ScriptPlayer::play_expect_widget}, {"expect_quit", &ScriptPlayer::play_expect_quit},
      {"screenshot", &ScriptPlayer::play_screenshot}, {"save", &ScriptPlayer::play_save},
      {"export", &ScriptPlayer::play_export},     {"save_status", &ScriptPlayer::play_save_status}};
  return players;
}

ScriptPlayer::Played ScriptPlayer::play_key(const StepInput& in) {
  const std::string spec = in.arg.get<std::string>();
  const bool tap = in.name != "key", hurried = in.name == "hurried_tap";
  return feed_key(in.io, spec, tap ? &in.keys : nullptr, /*modifiers_up_first=*/hurried) ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_click(const StepInput& in) {
  // feed_click counts its own phases: a click waiting for its widget stays in phase 0.
  return feed_click(in.io, in.arg, in.name == "ctrl_click", in.name == "shift_click") ? Played::done : Played::waiting;
}

ScriptPlayer::Played ScriptPlayer::play_right_click(const StepInput& in) {
  if (phase_ == 0) {
    if (in.arg.is_object()) {
      auto at = in.host.vertex_on_screen(in.arg.at("vertex").get<int>());
      if (!at) fail("the current frame shows no mesh");
      from_ = *at;
    } else {
      from_ = point(in.arg);
    }
  }
  return feed_right_click(in.io, from_) ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_type(const StepInput& in) {
  for (char c : in.arg.get<std::string>()) in.io.AddInputCharacter(static_cast<unsigned char>(c));
  return Played::done;
}

ScriptPlayer::Played ScriptPlayer::play_drag(const StepInput& in) {
  const auto& d = in.arg;
  if (phase_ == 0) {
    if (d.at("from").is_string()) {
      // From a named widget (the rotate ring, the scale handle), by an offset.
      const std::string label = d.at("from").get<std::string>();
      auto at = widgets().centre(label);
      if (!at) fail("no widget labelled '" + label + "' is on screen");
      const ImVec2 by = point(d.at("by"));
      from_ = *at;
      to_ = ImVec2(at->x + by.x, at->y + by.y);
    } else {
      from_ = point(d.at("from"));
      to_ = point(d.at("to"));
    }
  }
  return feed_drag(in.io, from_, to_, d.value("mod", "")) ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_drag_vertex(const StepInput& in) {
  const auto& d = in.arg;
  if (phase_ == 0) {
    const int vertex = d.at("vertex").get<int>();
    auto from = in.host.vertex_on_screen(vertex);
    std::optional<ImVec2> to;
    if (d.contains("by")) {  // an offset in image pixels from where the vertex is
      const ImVec2 by = point(d.at("by"));
      if (auto at = in.host.vertex_in_image(vertex)) to = in.host.image_to_screen(at->x + by.x, at->y + by.y);
    } else {
      const ImVec2 target = point(d.at("to"));
      to = in.host.image_to_screen(target.x, target.y);
    }
    if (!from || !to) fail("the current frame shows no mesh to drag");
    from_ = *from, to_ = *to;
  }
  return feed_drag(in.io, from_, to_, "") ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_drag_mesh(const StepInput& in) {
  const auto& d = in.arg;
  if (phase_ == 0) {
    auto centre = in.host.mesh_centre_on_screen();
    if (!centre) fail("the current frame shows no mesh to drag");
    const ImVec2 a = point(d.at("from")), b = point(d.at("to"));
    from_ = ImVec2(centre->x + a.x, centre->y + a.y);
    to_ = ImVec2(centre->x + b.x, centre->y + b.y);
  }
  return feed_drag(in.io, from_, to_, d.value("mod", "")) ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_move(const StepInput& in) {
  mouse_ = point(in.arg);
  return Played::done;
}

ScriptPlayer::Played ScriptPlayer::play_scroll(const StepInput& in) {
  in.io.MouseWheel = in.arg.get<float>();
  return Played::done;
}

ScriptPlayer::Played ScriptPlayer::play_frames(const StepInput& in) {
  return phase_ >= in.arg.get<int>() ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_wait_job(const StepInput& in) {
  // One frame first, so a job started by the previous step has been seen to start.
  if (phase_ > kMaxWaitFrames) fail("the background job did not end");
  return phase_ > 0 && !in.host.job_running() ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_wait_done(const StepInput& in) {
  const int n = in.arg.get<int>();
  if (phase_ > kMaxWaitFrames) fail("the background job did not reach " + std::to_string(n) + " frames");
  const int done_frames = in.host.job_frames_done();
  if (phase_ > 0 && done_frames < 0) fail("the background job ended before " + std::to_string(n) + " frames");
  return done_frames >= n ? Played::done : Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_expect_status(const StepInput& in) {
  const std::string want = in.arg.get<std::string>();
  if (in.host.status_line().find(want) == std::string::npos)
    fail("the status bar says \"" + in.host.status_line() + "\", not \"" + want + "\"");
  return Played::done;
}

ScriptPlayer::Played ScriptPlayer::play_expect_widget(const StepInput& in) {
  // What the last frame drew in sight: the widget registry keeps only visible widgets.
  const bool want = in.name == "expect_shown";
  const std::string label = in.arg.get<std::string>();
  if (widgets().centre(label).has_value() != want)
    fail("the widget '" + label + "' is " + (want ? "not on screen" : "on screen"));
  return Played::done;
}

ScriptPlayer::Played ScriptPlayer::play_expect_quit(const StepInput&) {
  // Played by the quit itself (the runner ends the loop); never done here.
  if (phase_ > kMaxQuitWaitFrames) fail("the session did not quit within " + std::to_string(kMaxQuitWaitFrames) + " frames");
  return Played::going;
}

ScriptPlayer::Played ScriptPlayer::play_screenshot(const StepInput& in) {
  if (!in.host.view_settled()) {
    if (++waited_ > kMaxDecodeWaitFrames) fail("the current frame was not decoded in time");
    return Played::waiting;
  }
  in.host.request_screenshot(in.arg.get<std::string>());
  return Played::at_once;  // taken after the frame this input goes into
}

ScriptPlayer::Played ScriptPlayer::play_save(const StepInput& in) {
  in.host.save_project_as(in.arg.get<std::string>());
  return Played::at_once;
}

ScriptPlayer::Played ScriptPlayer::play_export(const StepInput& in) {
  in.host.export_frame_table(in.arg.get<std::string>());
  return Played::at_once;
}

ScriptPlayer::Played ScriptPlayer::play_save_status(const StepInput& in) {
  in.host.save_status(in.arg.get<std::string>());
  return Played::at_once;
}

}  // namespace candide::gui
