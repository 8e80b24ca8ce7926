// The side panel (fit_panel.h): the current frame's record, a slider for every pose parameter,
// free AU and shape unit (Ctrl+click types a value), the view toggles and the adapter
// settings. A slider edit is one undo step: its "before" is taken when the slider activates,
// the step asked for when ImGui reports IsItemDeactivatedAfterEdit.
#include <algorithm>
#include <cmath>

#include "candide/geometry/projection.h"
#include "candide/fit/drag_fit.h"
#include "gui/fit_panel.h"
#include "gui/gui_style.h"
#include "gui/widget_registry.h"
#include "candide/render/overlay_style.h"

namespace candide::gui {

namespace {
// A unit on its bound: its slider turns amber, so a fit held by a limit is seen as one.
void push_bound_colour() {
  ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.55f, 0.35f, 0.05f, 1.0f));
  ImGui::PushStyleColor(ImGuiCol_SliderGrab, ImVec4(1.0f, 0.65f, 0.1f, 1.0f));
}
void pop_bound_colour() { ImGui::PopStyleColor(2); }

// The View section: what the frame view draws.
void draw_view_section(ViewState& view) {
  if (tracked_header("View", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Checkbox("Mesh (L)", &view.show_mesh);
    widgets().note("Mesh (L)");
    ImGui::SameLine(160);
    ImGui::Checkbox("Vertices", &view.show_vertices);
    ImGui::Checkbox("Onion skin", &view.show_onion);
    widgets().note("Onion skin");
    ImGui::SameLine(160);
    ImGui::Checkbox("Synthesised face", &view.show_synth);
    widgets().note("Synthesised face");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("The face the texture model makes for this fit (its reconstruction x̂, or x(b) before training), "
                        "drawn on the mesh");
    if (tracked_button("Reset zoom")) view.reset_zoom();
  }
}

// A combo whose box and items are tracked, so a script picks an item by its name; returns the
// index picked (or `shown`).
int tracked_combo(const char* label, const std::vector<const char*>& items, int shown) {
  const bool open = ImGui::BeginCombo(label, items[size_t(shown)]);
  widgets().note(label);
  int picked = shown;
  if (open) {
    for (size_t i = 0; i < items.size(); ++i) {
      if (ImGui::Selectable(items[i], int(i) == shown)) picked = int(i);
      widgets().note(items[i]);
    }
    ImGui::EndCombo();
  }
  return picked;
}

// The propagation's range: N frames, to the next key frame, or to the end; a change is asked
// for (request::SetRange). The range is the project's (Session::range), so it is saved and
// reopened with it.
void draw_range_settings(const Session& session, Requests& asked) {
  using Range = Session::Range;
  const Range range_of[] = {Range::frames, Range::next_key, Range::end};
  const Range range = range_of[tracked_combo("range", {"N frames", "to the next key frame", "to the end"},
                                             static_cast<int>(session.range))];
  int span = session.range_frames;
  if (range == Range::frames) {
    ImGui::InputInt("frames", &span, 10, 100);
    span = std::max(1, span);
  }
  if (range != session.range || span != session.range_frames) asked.push_back(request::SetRange{range, span});
}

// Whether `edited` differs from `was` in what the Adapter section edits (and clamps).
bool adapter_edited(const TrackerSettings& edited, const TrackerSettings& was) {
  const DecoupledSettings &d = edited.decoupled, &w = was.decoupled;
  return edited.method != was.method || edited.error != was.error || d.features != w.features ||
         d.ransac_iterations != w.ransac_iterations || d.threshold_px != w.threshold_px ||
         d.texture_term != w.texture_term;
}

// The method and its settings, edited on a copy of the project's and asked for when changed.
void draw_method_settings(const TrackerSettings& was, Requests& asked) {
  TrackerSettings s = was;
  // The engine's list, in its order (core/adapter_names.h).
  const std::vector<Method>& methods = all_methods();
  std::vector<const char*> names;
  int m = 0;
  for (size_t i = 0; i < methods.size(); ++i) {
    names.push_back(to_string(methods[i]));
    if (s.method == methods[i]) m = int(i);
  }
  s.method = methods[size_t(tracked_combo("method", names, m))];
  const int e = tracked_combo("error", {"Eq. 4 (texture model)", "Eq. 7 (previous frame)"}, s.error == ErrorKind::pca ? 0 : 1);
  s.error = e == 0 ? ErrorKind::pca : ErrorKind::previous;
  if (s.method == Method::decoupled) {
    DecoupledSettings& d = s.decoupled;
    ImGui::InputInt("features", &d.features, 10, 50);
    ImGui::InputInt("RANSAC iterations", &d.ransac_iterations, 50, 200);
    ImGui::InputDouble("RANSAC threshold px", &d.threshold_px, 0.5, 1.0, "%.1f");
    ImGui::Checkbox("texture term (Eq. 4)", &d.texture_term);
    d.features = std::clamp(d.features, 4, 2000);
    d.ransac_iterations = std::clamp(d.ransac_iterations, 1, 100000);
    d.threshold_px = std::max(0.1, d.threshold_px);
  }
  if (adapter_edited(s, was)) asked.push_back(request::SetSettings{s});
}

// The Adapter section: the method, its settings and the propagation's range, all the
// project's (saved with it), their changes asked for.
void draw_adapter_section(const Session& session, bool locked, bool& follow, Requests& asked) {
  if (tracked_header("Adapter", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(locked);
    ImGui::PushItemWidth(-145);
    draw_method_settings(session.settings(), asked);
    draw_range_settings(session, asked);
    ImGui::PopItemWidth();
    bool stop = session.stop_on_lost;
    if (ImGui::Checkbox("Stop at a lost frame", &stop)) asked.push_back(request::SetStopOnLost{stop});
    widgets().note("Stop at a lost frame");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Unticked (the default, as candide track): after a lost frame the run re-detects the face on the "
                        "next frames and resumes from the first accepted detection; a key frame is never overwritten");
    ImGui::Checkbox("View follows the run", &follow);
    ImGui::EndDisabled();
  }
}

// What the sliders share in one UI frame: one starting fit for the pose and AU sliders, so
// two edits in one frame build on each other.
struct Sliders {
  const Session& session;
  DragState& drag;
  bool locked;
  Requests& asked;
  Eigen::VectorXd b;
};

void draw_frame_summary(const Session& session, const RunComparison& last_run) {
  const int f = session.current;
  const FrameRecord& r = session.record(f);
  ImGui::Text("Frame %d", f);
  ImGui::SameLine(110);
  ImGui::TextColored(status_text_colour(r.status), "%s", to_string(r.status));
  if (r.source != RecordSource::none) {
    ImGui::SameLine();
    ImGui::TextDisabled("by %s", to_string(r.source));
  }
  // Relative to the lost threshold first: that number compares across frames and runs.
  if (std::isfinite(relative_error(r)))
    ImGui::TextDisabled("error %.2f of lost  (Eq. 4: %.2f of %.2f)", relative_error(r), r.error, r.lost_threshold);
  else if (std::isfinite(r.error)) ImGui::TextDisabled("texture error (Eq. 4) %.2f, no lost threshold", r.error);
  else ImGui::TextDisabled("texture error: not scored");
  // What the last run did to this frame's earlier fit, both errors on that run's scale.
  if (const FitChange* c = last_run.of(session, f)) {
    if (c->kept_earlier) ImGui::TextDisabled("%s kept its earlier fit", last_run.run.c_str());
    else ImGui::TextDisabled("%s moved its fit %.1f px", last_run.run.c_str(), c->moved_px);
    widgets().note_rect("last run change", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    if (!c->kept_earlier && std::isfinite(c->before) && std::isfinite(c->after))
      ImGui::TextDisabled("error %.3f → %.3f of lost on its scale (%s)", c->before, c->after, c->better() ? "better" : "worse");
  }
}

// A pose or AU slider over b[index]; an edit is one undo step.
void fit_slider(Sliders& s, const char* label, int index, double lo, double hi, const char* format) {
  const int f = s.session.current;
  double v = s.b[index];
  const bool at_bound = s.session.has_fit(f) && (v <= lo + 1e-6 * (hi - lo) || v >= hi - 1e-6 * (hi - lo));
  if (at_bound) push_bound_colour();
  const bool changed = ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &lo, &hi, format);
  if (at_bound) pop_bound_colour();
  widgets().note(label);
  if (ImGui::IsItemActivated()) s.drag.slider_before = s.session.record(f);
  if (changed && !s.locked) {
    s.b[index] = v;
    s.asked.push_back(request::SetFit{s.b});
  }
  if (ImGui::IsItemDeactivatedAfterEdit() && !s.locked)
    s.asked.push_back(request::PushStep{std::string("edit ") + label, s.drag.slider_before});
}

void draw_pose_sliders(Sliders& s) {
  const cv::Size size = s.session.frame_size();
  if (tracked_header("Pose", ImGuiTreeNodeFlags_DefaultOpen)) {
    fit_slider(s, "rotation x", 0, -60, 60, "%.1f°");
    fit_slider(s, "rotation y", 1, -60, 60, "%.1f°");
    fit_slider(s, "rotation z", 2, -60, 60, "%.1f°");
    fit_slider(s, "translation x", 3, 0, size.width, "%.1f px");
    fit_slider(s, "translation y", 4, 0, size.height, "%.1f px");
    fit_slider(s, "scale", 5, 0.05 * size.height, 2.0 * size.height, "%.1f px/unit");
  }
}

void draw_au_sliders(Sliders& s) {
  const int f = s.session.current;
  if (tracked_header("Animation units", ImGuiTreeNodeFlags_DefaultOpen)) {
    const ShapeBasis& basis = s.session.basis();
    for (int j = 0; j < basis.free_count(); ++j) {
      const auto& unit = s.session.model().animation_units[basis.unit_indices()[j]];
      // The unit's name shows; the code keeps labels unique for scripts and ImGui ids.
      const std::string label = unit.name + "##" + basis.unit_codes()[j];
      fit_slider(s, label.c_str(), kPoseParams + j, basis.range(j).lo, basis.range(j).hi, "%.2f");
    }
    if (tracked_button("Reset AUs") && s.session.has_fit(f)) {
      const FrameRecord before = s.session.record(f);
      s.b.tail(basis.free_count()).setZero();
      s.asked.push_back(request::SetFit{s.b});
      s.asked.push_back(request::PushStep{"reset AUs", before});
    }
    ImGui::SameLine();
    if (tracked_button("Clear pins")) s.asked.push_back(request::ClearPins{});
  }
}

// σ belongs to the person, not the frame: an edit here moves every frame's mesh.
void draw_shape_units(const Sliders& s) {
  if (!tracked_header("Shape units (whole video)")) return;
  ImGui::Checkbox("Shape: vertex drags solve the SUs too", &s.drag.shape_unlocked);
  widgets().note("Shape: vertex drags solve the SUs too");
  Eigen::VectorXd sigma = s.session.basis().shape_parameters();
  const DragFitSettings limits;  // the range vertex drags keep σ in
  const double lo = limits.su_lo, hi = limits.su_hi;
  for (int j = 0; j < sigma.size(); ++j) {
    const std::string label = s.session.model().shape_units[j].name + "##su" + std::to_string(j);
    double v = sigma[j];
    const bool at_bound = v <= lo + 1e-6 || v >= hi - 1e-6;
    if (at_bound) push_bound_colour();
    const bool changed = ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &v, &lo, &hi, "%.3f");
    if (at_bound) pop_bound_colour();
    widgets().note(label.c_str());
    if (ImGui::IsItemActivated()) s.drag.sigma_before = sigma;
    if (changed && !s.locked) {
      sigma[j] = std::clamp(v, lo, hi);
      s.asked.push_back(request::SetSigma{sigma});
    }
    if (ImGui::IsItemDeactivatedAfterEdit() && !s.locked)
      s.asked.push_back(request::PushSigmaStep{"edit shape unit " + s.session.model().shape_units[j].name, s.drag.sigma_before});
  }
  const bool reset = tracked_button("Reset SUs");
  ImGui::TextWrapped("The shape is the person's, for the whole video: a change re-fits the other key frames' pose "
                     "and AUs so their vertices stay where they were approved.");
  if (reset) {
    s.asked.push_back(request::SetSigma{Eigen::VectorXd::Zero(sigma.size())});
    s.asked.push_back(request::PushSigmaStep{"reset shape units", sigma});
  }
}

}  // namespace

Requests draw_fit_panel(const FitPanelState& state, const Session& session, const FitPanelInfo& info) {
  Requests asked;
  draw_frame_summary(session, info.last_run);
  if (tracked_header("Texture", ImGuiTreeNodeFlags_DefaultOpen)) draw_texture_panel(state.texture, session, info.trained);
  Sliders sliders{session, state.drag, info.locked, asked, session.starting_fit(session.current)};
  ImGui::BeginDisabled(info.locked);
  ImGui::PushItemWidth(-145);
  draw_pose_sliders(sliders);
  draw_au_sliders(sliders);
  draw_shape_units(sliders);
  ImGui::PopItemWidth();
  ImGui::EndDisabled();

  draw_view_section(state.view);
  draw_adapter_section(session, info.locked, state.follow, asked);
  return asked;
}

}  // namespace candide::gui
