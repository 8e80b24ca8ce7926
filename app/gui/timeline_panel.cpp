// The timeline: one cell per frame coloured by status (key / adapted / propagated / lost /
// redetected / none), the texture-error curve over it, a mark over every frame flagged for
// review (the landmarks disagree with the fit: track/review_check.h), the current frame, and
// click-or-drag to seek. The wheel zooms the span shown, so a 50-frame run is visible on a
// 5000-frame video. Drawn in steps: the shown window, the header (legend, span, tools), then
// the strip's layers (status cells, error curve, review marks, ruler, cursor).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gui/background_job.h"
#include "gui/gui_layout.h"
#include "gui/session.h"
#include "gui/timeline_panel.h"
#include "gui/widget_registry.h"
#include "candide/render/overlay_style.h"
#include "candide/track/review_check.h"

namespace candide::gui {

namespace {
ImU32 status_u32(FrameStatus s, float alpha = 1.0f) {
  const Rgba c = status_colour(s);
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}
// When frames are narrower than a pixel, a column shows its most telling status: a lost
// frame must never hide behind its propagated neighbours.
int rank(FrameStatus s) {
  switch (s) {
    case FrameStatus::lost: return 5;
    case FrameStatus::redetected: return 4;
    case FrameStatus::key: return 3;
    case FrameStatus::adapted: return 2;
    case FrameStatus::propagated: return 1;
    case FrameStatus::none: return 0;
  }
  return 0;
}
// Flagged for review: its own colour (teal), distinct from every status's.
constexpr ImU32 kReviewColour = IM_COL32(40, 235, 200, 255);

// The shown window [first, first + span) keeps the current frame inside, a little in.
void keep_current_in_view(TimelineState& state, int n, int cur, int& span) {
  if (state.span <= 0) state.span = std::min(n, 300);
  int& first = state.first;
  span = std::clamp(state.span, std::min(n, 20), n);
  if (cur < first + span / 10) first = cur - span / 10;
  if (cur > first + span - 1 - span / 10) first = cur - span + 1 + span / 10;
  first = std::clamp(first, 0, n - span);
}

void draw_legend() {
  const FrameStatus legend[] = {FrameStatus::key,  FrameStatus::adapted,    FrameStatus::propagated,
                                FrameStatus::lost, FrameStatus::redetected, FrameStatus::none};
  for (FrameStatus s : legend) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetTextLineHeight();
    dl->AddRectFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + 12, p.y + h - 3), status_u32(s), 2);
    ImGui::Dummy(ImVec2(14, h));
    ImGui::SameLine();
    ImGui::TextUnformatted(to_string(s));
    ImGui::SameLine(0, 14);
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  dl->AddTriangleFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + 12, p.y + 3), ImVec2(p.x + 6, p.y + h - 3), kReviewColour);
  ImGui::Dummy(ImVec2(14, h));
  ImGui::SameLine();
  ImGui::TextUnformatted("review");
  ImGui::SameLine(0, 14);
}

void draw_span_label(int first, int span, int n) {
  // The shown span; shorter when the window is narrow (800 px), rather than clipped.
  char shown[96];
  std::snprintf(shown, sizeof shown, "|  frames %d–%d of %d  (wheel zooms)", first, first + span - 1, n);
  if (ImGui::GetCursorPosX() + ImGui::CalcTextSize(shown).x > ImGui::GetWindowContentRegionMax().x)
    std::snprintf(shown, sizeof shown, "|  %d–%d of %d", first, first + span - 1, n);
  ImGui::TextDisabled("%s", shown);
}

// The review tools and the worst frame, at the right end (on a line of their own when the
// window is too narrow for the legend beside them).
void draw_tools(bool busy, Requests& out) {
  const char* tools[] = {"Check this frame", "Next frame to review", "Jump to worst frame"};
  const float right = ImGui::GetWindowContentRegionMax().x - buttons_width({tools[0], tools[1], tools[2]});
  ImGui::SameLine();
  if (ImGui::GetCursorPosX() > right) ImGui::NewLine();
  else ImGui::SameLine(right);
  ImGui::BeginDisabled(busy);
  if (tracked_button(tools[0])) out.push_back(request::CheckFrame{});
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Run the landmark detector on this frame and compare its 68 points with the fit (C)");
  ImGui::SameLine();
  if (tracked_button(tools[1])) out.push_back(request::NextToReview{});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The next frame after this one whose review distance is above %.2f (R)", kReviewFlag);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (tracked_button(tools[2])) out.push_back(request::JumpToWorst{});
}

// Where the strip is on the screen and which frames it shows.
struct Strip {
  ImDrawList* dl;
  int first, span, n;
  float x0, width, curve_h, y_curve, y_strip, y_ruler;
  float strip = 18;
  float per_frame;
  float frame_x(double fr) const { return x0 + float((fr - first) * per_frame); }
  int columns() const { return std::min(span, int(width)); }
  // Column c's frames [a, e).
  void column(int c, int& a, int& e) const {
    const int cs = columns();
    a = first + int(std::floor(double(c) * span / cs));
    e = std::max(a + 1, first + int(std::floor(double(c + 1) * span / cs)));
  }
};

// Status cells, one per column or per frame, whichever is coarser.
void draw_status_cells(const Strip& s, const Session& session) {
  for (int c = 0; c < s.columns(); ++c) {
    int a, e;
    s.column(c, a, e);
    FrameStatus st = FrameStatus::none;
    for (int fr = a; fr < e && fr < s.n; ++fr)
      if (rank(session.record(fr).status) > rank(st)) st = session.record(fr).status;
    const float xa = s.frame_x(a), xb = std::max(s.frame_x(e) - (s.per_frame > 3 ? 1.0f : 0.0f), xa + 1);
    s.dl->AddRectFilled(ImVec2(xa, s.y_strip + 1), ImVec2(xb, s.y_strip + s.strip - 1),
                        st == FrameStatus::none ? IM_COL32(60, 62, 68, 255) : status_u32(st));
  }
}

// The error curve: each fit's error over its run's lost threshold (1 = lost), so runs with
// different texture models share one scale and the lost line stays put. A span where no
// frame has a threshold (an older project) shows the raw Eq. 4 error, scaled to its maximum.
void draw_error_curve(const Strip& s, const Session& session) {
  ImDrawList* dl = s.dl;
  const int first = s.first, span = s.span;
  const float x0 = s.x0, width = s.width, y_strip = s.y_strip, curve_h = s.curve_h;
  bool relative = false;
  for (int fr = first; fr < first + span && !relative; ++fr) relative = std::isfinite(relative_error(session.record(fr)));
  const auto value = [&](int fr) { return relative ? relative_error(session.record(fr)) : session.record(fr).error; };
  double top = 0;
  for (int fr = first; fr < first + span; ++fr)
    if (std::isfinite(value(fr))) top = std::max(top, value(fr));
  const double largest = top;
  if (relative) top = std::max(top, 1.25);  // the lost line always in view
  if (top <= 0) return;
  if (relative) {
    const float y_lost = y_strip - 3 - float(1.0 / top) * (curve_h - 8);
    dl->AddLine(ImVec2(x0, y_lost), ImVec2(x0 + width, y_lost), IM_COL32(235, 80, 70, 150), 1.0f);
  }
  std::vector<ImVec2> line;
  auto flush = [&]() {
    if (line.size() > 1) dl->AddPolyline(line.data(), int(line.size()), IM_COL32(255, 140, 60, 255), 0, 1.5f);
    line.clear();
  };
  for (int fr = first; fr < first + span; ++fr) {
    const double e = value(fr);
    if (!std::isfinite(e)) {
      flush();
      continue;
    }
    line.emplace_back(s.frame_x(fr + 0.5), y_strip - 3 - float(e / top) * (curve_h - 8));
  }
  flush();
  char label[64];
  if (relative) std::snprintf(label, sizeof label, "error / lost (red line = 1)  max %.2f", largest);
  else std::snprintf(label, sizeof label, "error (Eq. 4)  max %.3g", largest);
  dl->AddText(ImVec2(x0 + 6, s.y_curve + 2), IM_COL32(255, 170, 110, 220), label);
}

// Review marks: a teal notch over each column holding a flagged frame, atop the status strip.
void draw_review_marks(const Strip& s, const Session& session) {
  for (int c = 0; c < s.columns(); ++c) {
    int a, e;
    s.column(c, a, e);
    bool flagged = false;
    for (int fr = a; fr < e && fr < s.n && !flagged; ++fr) flagged = flagged_for_review(session.record(fr));
    if (!flagged) continue;
    const float xm = (s.frame_x(a) + s.frame_x(e)) * 0.5f, w = std::max(3.0f, std::min(6.0f, s.per_frame * 0.5f));
    s.dl->AddTriangleFilled(ImVec2(xm - w, s.y_strip - 9), ImVec2(xm + w, s.y_strip - 9), ImVec2(xm, s.y_strip),
                            kReviewColour);
  }
}

// Ruler: a tick every "nice" number of frames.
void draw_ruler(const Strip& s) {
  int step = 1;
  for (int k : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000})
    if (k * s.per_frame >= 60) {
      step = k;
      break;
    }
  for (int fr = (s.first / step) * step; fr < s.first + s.span; fr += step) {
    if (fr < s.first) continue;
    const float x = s.frame_x(fr);
    s.dl->AddLine(ImVec2(x, s.y_ruler), ImVec2(x, s.y_ruler + 4), IM_COL32(150, 150, 150, 255));
    char t[16];
    std::snprintf(t, sizeof t, "%d", fr);
    s.dl->AddText(ImVec2(x + 2, s.y_ruler + 1), IM_COL32(150, 150, 150, 255), t);
  }
}

// The current frame, and a running job's range.
void draw_cursor(const Strip& s, int cur, const BackgroundJob* job) {
  ImDrawList* dl = s.dl;
  if (job) {
    const float a = s.frame_x(std::min(job->from(), job->to())), b = s.frame_x(std::max(job->from(), job->to()) + 1);
    dl->AddRect(ImVec2(a, s.y_curve), ImVec2(b, s.y_strip + s.strip), IM_COL32(120, 200, 255, 200), 0, 0, 1.5f);
  }
  const float xc = s.frame_x(cur + 0.5);
  dl->AddLine(ImVec2(xc, s.y_curve), ImVec2(xc, s.y_ruler), IM_COL32(255, 255, 255, 255), 2.0f);
  dl->AddTriangleFilled(ImVec2(xc - 5, s.y_curve), ImVec2(xc + 5, s.y_curve), ImVec2(xc, s.y_curve + 6),
                        IM_COL32(255, 255, 255, 255));
}
}  // namespace

Requests draw_timeline(TimelineState& state, const Session& session, const BackgroundJob* job) {
  Requests out;
  const int n = session.frame_count(), cur = session.current;
  int span = 0;
  keep_current_in_view(state, n, cur, span);
  const int first = state.first;

  // Header: the legend and the tools that act on the whole sequence.
  draw_legend();
  draw_span_label(first, span, n);
  draw_tools(job != nullptr, out);

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float width = avail.x, height = avail.y - 2;
  const float strip = 18, ruler = 16;
  const float curve_h = height - strip - ruler;
  ImGui::InvisibleButton("##timeline", ImVec2(width, height));
  const bool hovered = ImGui::IsItemHovered();
  if (ImGui::IsItemActive()) {
    const float t = (ImGui::GetIO().MousePos.x - origin.x) / width;
    out.push_back(request::GoTo{first + int(std::floor(t * span))});
  }
  if (hovered && ImGui::GetIO().MouseWheel != 0)
    state.span = std::clamp(int(span * std::pow(0.8f, ImGui::GetIO().MouseWheel)), 20, n);

  Strip s{ImGui::GetWindowDrawList(), first, span, n, origin.x, width, curve_h, origin.y, origin.y + curve_h,
          origin.y + curve_h + strip, strip, width / span};
  s.dl->AddRectFilled(ImVec2(s.x0, s.y_curve), ImVec2(s.x0 + width, s.y_strip), IM_COL32(24, 26, 30, 255));
  draw_status_cells(s, session);
  draw_error_curve(s, session);
  draw_review_marks(s, session);
  draw_ruler(s);
  draw_cursor(s, cur, job);
  return out;
}

}  // namespace candide::gui
