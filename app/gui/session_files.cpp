// Where a session's work is kept, and what happens when one is opened or left: a video
// opens with its project when one exists (in the default place or beside the video), a
// newer autosave is offered, and quitting or opening something else with unsaved work or a
// run in progress asks first (Save / Discard / Cancel), cancelling the run but keeping the
// frames it fitted.
#include <GLFW/glfw3.h>
#include <algorithm>
#include <filesystem>
#include <thread>

#include "gui/gui_layout.h"
#include "gui/project_safekeeping.h"
#include "gui/studio_app.h"
#include "gui/widget_registry.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

namespace {
int fitted_count(const Session& s) {
  int n = 0;
  for (const auto& r : s.frames()) n += r.b.size() > 0;
  return n;
}
}  // namespace

std::string StudioApp::default_project_path(const std::string& media) const {
  // Headless sessions keep everything in the output folder; a window proposes a place
  // beside the video (or image folder), named after it: not the working directory, which
  // is wherever the tool happened to be started.
  const fs::path m = fs::absolute(media).lexically_normal();
  const fs::path named = m.filename().empty() ? m.parent_path() : m;  // "frames/" names the folder
  return options_.headless ? (fs::path(options_.out_dir) / "project.json").string()
                           : (named.parent_path() / (named.stem().string() + ".candide.json")).string();
}

void StudioApp::adopt_session(std::unique_ptr<Session> s, const std::string& opened) {
  session_ = std::move(s);
  std::error_code ec;
  if (session_->project_path.empty()) {
    // A video: its project, when one exists in the default place or beside the video.
    const std::string media = session_->media_path();
    const std::string beside =
        (fs::path(media).parent_path() / (fs::path(media).stem().string() + ".candide.json")).string();
    // A window's first saves once went into the working directory: such a project is found too.
    const std::string older = options_.headless ? beside : (fs::current_path() / fs::path(beside).filename()).string();
    for (const std::string& candidate : {default_project_path(media), beside, older}) {
      if (!fs::exists(candidate, ec)) continue;
      try {
        auto p = Session::open(candidate, session_->model_path(), session_->cache().max_bytes());
        session_ = std::move(p);
        set_status("Opened " + fs::path(media).filename().string() + " with its project " + candidate + ".");
      } catch (const InputError& e) {
        set_status(std::string("Kept the project closed: ") + e.what());
      }
      break;
    }
    if (session_->project_path.empty()) session_->project_path = default_project_path(media);
  }
  // An autosave newer than the project (or with no project at all) means the last session
  // ended without saving: offer it.
  const std::string a = Session::autosave_path_for(session_->project_path);
  autosave_.offer = fs::exists(a, ec) && (!fs::exists(session_->project_path, ec) ||
                                          fs::last_write_time(a, ec) >= fs::last_write_time(session_->project_path, ec));
  autosave_.offered_frames = autosave_.offer ? fitted_frames_in(a) : -1;
  autosave_.session_began_with = fitted_count(*session_);
  reopen_trained_models();
  files_.recent.add(opened);
}

void StudioApp::restore_autosave() {
  const std::string a = Session::autosave_path_for(session_->project_path);
  try {
    session_->apply_project(load_project(a), a);
    session_->mark_unsaved();  // restored work is not in the project file yet
    autosave_.session_began_with = fitted_count(*session_);
    reopen_trained_models();
    set_status("Restored the autosave (" + std::to_string(autosave_.session_began_with) + " fitted frames); Ctrl+S keeps it.");
  } catch (const InputError& e) {
    set_status(e.what());
  }
}

bool StudioApp::has_unsaved_work() const { return session_->unsaved() || jobs_.job != nullptr; }

void StudioApp::request_quit() {
  if (!has_unsaved_work()) {
    quit_ = true;
    return;
  }
  open_save_prompt(true, {}, nullptr);
}

void StudioApp::request_open(const std::string& path) {
  // Opened (and so checked) first: only a file that opens may cost the person a prompt.
  std::unique_ptr<Session> opened;
  try {
    opened = Session::open(path, session_->model_path(), session_->cache().max_bytes());
  } catch (const std::exception& e) {
    return set_status(e.what());
  }
  if (!has_unsaved_work()) return replace_session(std::move(opened), path);
  open_save_prompt(false, path, std::move(opened));
}

void StudioApp::replace_session(std::unique_ptr<Session> s, const std::string& path) {
  // Models trained on the other media do not carry over (the new project's own are
  // reopened by adopt_session); neither do the view's pictures.
  trained_.reset();
  texture_.forget();
  view_.forget_picture();
  frame_list_.forget();
  drag_.forget();
  jobs_.refused.clear();
  last_run_ = RunComparison{};
  status_.clear();
  adopt_session(std::move(s), path);
  std::snprintf(files_.path_field, sizeof files_.path_field, "%s", path.c_str());
  if (status_.empty()) set_status("Opened " + path + " (" + std::to_string(session_->frame_count()) + " frames).");
}

void StudioApp::open_save_prompt(bool quit, const std::string& open_path, std::unique_ptr<Session> opened) {
  files_.prompt = SavePrompt{};
  files_.prompt.open = true;
  files_.prompt.quit = quit;
  files_.prompt.open_path = open_path;
  files_.prompt.opened = std::move(opened);
  files_.prompt.run_when_opened = jobs_.job != nullptr;
}

void StudioApp::finish_run_for_prompt() {
  if (!jobs_.job) return;
  // The run stops; what it fitted so far stays in the session (and so in what is saved).
  jobs_.job->cancel();
  while (!jobs_.job->finished()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  poll_job();
}

namespace {

// The save prompt's sentences: the project, its fitted frames, the run, the question; for a
// project never saved its proposed place, which the person may change; why the last Save
// failed.
void draw_save_prompt_text(SavePrompt& p, const Session& session, bool running, bool first) {
  ImGui::TextUnformatted(fs::path(session.project_path).filename().string().c_str());
  ImGui::Text("%d fitted frames, with changes not saved.", fitted_count(session));
  // Always one line, whether or not the run is still going.
  if (running) ImGui::TextUnformatted("A run is in progress: it will be stopped, and the frames it fitted kept.");
  else if (p.run_when_opened) ImGui::TextUnformatted("The run has ended; the frames it fitted are kept.");
  if (p.quit) ImGui::TextUnformatted("Save before quitting?");
  else ImGui::Text("Save before opening %s?", fs::path(p.open_path).filename().string().c_str());
  if (first) {
    if (p.save_path[0] == 0) std::snprintf(p.save_path, sizeof p.save_path, "%s", session.project_path.c_str());
    ImGui::TextUnformatted("Save to:");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##prompt_save_path", p.save_path, sizeof p.save_path);
    widgets().note_rect("prompt: path", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  }
  if (!p.save_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("Not saved: %s", p.save_error.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace

void StudioApp::draw_save_prompt() {
  // The prompt keeps one size and place while it is open: a run that ends, or a fitted count
  // that gains a digit, must not move the buttons under a pointer on its way to one of them
  // (a click meant for Save landed beside it and the session quit unsaved).
  if (!begin_centred_modal("Unsaved changes", 34)) return;
  ++files_.prompt.frames_drawn;
  widgets().note_rect("save prompt", ImGui::GetWindowPos(),
                      ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                             ImGui::GetWindowPos().y + ImGui::GetWindowSize().y));
  // A project never saved is not written without showing where.
  const bool first = first_save();
  draw_save_prompt_text(files_.prompt, *session_, jobs_.job != nullptr, first);
  // Named "prompt: …" for scripts, apart from the toolbar's Save.
  const auto button = [](const char* label) {
    const bool clicked = ImGui::Button(label);
    widgets().note_rect(std::string("prompt: ") + label, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    return clicked;
  };
  const bool save_clicked = button("Save");
  ImGui::SameLine();
  const bool discard_clicked = button("Discard");
  ImGui::SameLine();
  // Esc is Cancel, also while the path field has the keyboard: the field is the prompt's own.
  const bool cancel_clicked = button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false);
  if (save_clicked || discard_clicked) {
    finish_run_for_prompt();
    // A save that failed (a full disk, a track holding the project) leaves the prompt open,
    // with the reason in the status line: quitting then would lose the session.
    if (save_clicked) {
      const std::string to = first ? std::string(files_.prompt.save_path) : session_->project_path;
      const auto refused = refuse_save_target(to, files_.prompt.confirmed);
      if (refused || !save_to(to)) {
        files_.prompt.save_error = refused ? *refused : status_;
        ImGui::EndPopup();
        return;
      }
    }
    SavePrompt done = std::move(files_.prompt);
    files_.prompt = SavePrompt{};
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    if (done.quit) {
      files_.discarded = discard_clicked;  // the person chose to drop it: no autosave on the way out
      quit_ = true;
    } else {
      // The work is saved, or replaced by the checked file the person chose to open.
      replace_session(std::move(done.opened), done.open_path);
    }
    return;
  }
  if (cancel_clicked) {
    files_.prompt = SavePrompt{};
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void StudioApp::poll_file_picker() {
  if (auto chosen = files_.picker.take_result(); chosen && !chosen->empty()) {
    std::snprintf(files_.path_field, sizeof files_.path_field, "%s", chosen->c_str());
    request_open(*chosen);
  }
}

}  // namespace candide::gui
