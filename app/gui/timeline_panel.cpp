// The timeline: one cell per frame coloured by status (key / adapted / propagated / lost /
// redetected / none), the texture-error curve over it, a mark over every frame flagged for
// review (the landmarks disagree with the fit: track/review_check.h), the current frame, and
// click-or-drag to seek. The wheel zooms the span shown, so a 50-frame run is visible on a
// 5000-frame video.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gui/studio_app.h"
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
}  // namespace

void StudioApp::draw_timeline() {
  const int n = session_->frame_count(), cur = session_->current;
  if (timeline_span_ <= 0) timeline_span_ = std::min(n, 300);
  // The shown window [first, first + span) keeps the current frame inside, a little in.
  int& first = timeline_first_;
  const int span = std::clamp(timeline_span_, std::min(n, 20), n);
  if (cur < first + span / 10) first = cur - span / 10;
  if (cur > first + span - 1 - span / 10) first = cur - span + 1 + span / 10;
  first = std::clamp(first, 0, n - span);

  // Header: the legend and the tools that act on the whole sequence.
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
  {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetTextLineHeight();
    dl->AddTriangleFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + 12, p.y + 3), ImVec2(p.x + 6, p.y + h - 3), kReviewColour);
    ImGui::Dummy(ImVec2(14, h));
    ImGui::SameLine();
    ImGui::TextUnformatted("review");
    ImGui::SameLine(0, 14);
  }
  {
    // The shown span; shorter when the window is narrow (800 px), rather than clipped.
    char shown[96];
    std::snprintf(shown, sizeof shown, "|  frames %d–%d of %d  (wheel zooms)", first, first + span - 1, n);
    if (ImGui::GetCursorPosX() + ImGui::CalcTextSize(shown).x > ImGui::GetWindowContentRegionMax().x)
      std::snprintf(shown, sizeof shown, "|  %d–%d of %d", first, first + span - 1, n);
    ImGui::TextDisabled("%s", shown);
  }
  // The review tools and the worst frame, at the right end (on a line of their own when the
  // window is too narrow for the legend beside them).
  const char* tools[] = {"Check this frame", "Next frame to review", "Jump to worst frame"};
  const ImGuiStyle& style = ImGui::GetStyle();
  float tools_width = 0;
  for (const char* t : tools) tools_width += ImGui::CalcTextSize(t).x + 2 * style.FramePadding.x + style.ItemSpacing.x;
  const float right = ImGui::GetWindowContentRegionMax().x - tools_width;
  ImGui::SameLine();
  if (ImGui::GetCursorPosX() > right) ImGui::NewLine();
  else ImGui::SameLine(right);
  ImGui::BeginDisabled(job_ != nullptr);
  if (tracked_button(tools[0])) check_frame();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Run the landmark detector on this frame and compare its 68 points with the fit (C)");
  ImGui::SameLine();
  if (tracked_button(tools[1])) next_frame_to_review();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The next frame after this one whose review distance is above %.2f (R)", kReviewFlag);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (tracked_button(tools[2])) {
    const int w = worst_frame();
    if (w >= 0) go_to(w);
    else set_status("No scored frame to jump to yet.");
  }

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float width = avail.x, height = avail.y - 2;
  const float strip = 18, ruler = 16;
  const float curve_h = height - strip - ruler;
  ImGui::InvisibleButton("##timeline", ImVec2(width, height));
  const bool hovered = ImGui::IsItemHovered();
  if (ImGui::IsItemActive()) {
    const float t = (ImGui::GetIO().MousePos.x - origin.x) / width;
    go_to(first + int(std::floor(t * span)));
  }
  if (hovered && ImGui::GetIO().MouseWheel != 0)
    timeline_span_ = std::clamp(int(span * std::pow(0.8f, ImGui::GetIO().MouseWheel)), 20, n);

  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float x0 = origin.x, y_curve = origin.y, y_strip = origin.y + curve_h, y_ruler = y_strip + strip;
  dl->AddRectFilled(ImVec2(x0, y_curve), ImVec2(x0 + width, y_strip), IM_COL32(24, 26, 30, 255));
  const float per_frame = width / span;
  const auto frame_x = [&](double fr) { return x0 + float((fr - first) * per_frame); };

  // Status cells, one per column or per frame, whichever is coarser.
  const int columns = std::min(span, int(width));
  for (int c = 0; c < columns; ++c) {
    const int a = first + int(std::floor(double(c) * span / columns));
    const int e = std::max(a + 1, first + int(std::floor(double(c + 1) * span / columns)));
    FrameStatus s = FrameStatus::none;
    for (int fr = a; fr < e && fr < n; ++fr)
      if (rank(session_->record(fr).status) > rank(s)) s = session_->record(fr).status;
    const float xa = frame_x(a), xb = std::max(frame_x(e) - (per_frame > 3 ? 1.0f : 0.0f), xa + 1);
    dl->AddRectFilled(ImVec2(xa, y_strip + 1), ImVec2(xb, y_strip + strip - 1),
                      s == FrameStatus::none ? IM_COL32(60, 62, 68, 255) : status_u32(s));
  }

  // The error curve: each fit's error over its run's lost threshold (1 = lost), so runs with
  // different texture models share one scale and the lost line stays put. A span where no
  // frame has a threshold (an older project) shows the raw Eq. 4 error, scaled to its maximum.
  bool relative = false;
  for (int fr = first; fr < first + span && !relative; ++fr) relative = std::isfinite(relative_error(session_->record(fr)));
  const auto value = [&](int fr) { return relative ? relative_error(session_->record(fr)) : session_->record(fr).error; };
  double top = 0;
  for (int fr = first; fr < first + span; ++fr)
    if (std::isfinite(value(fr))) top = std::max(top, value(fr));
  const double largest = top;
  if (relative) top = std::max(top, 1.25);  // the lost line always in view
  if (top > 0) {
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
      line.emplace_back(frame_x(fr + 0.5), y_strip - 3 - float(e / top) * (curve_h - 8));
    }
    flush();
    char label[64];
    if (relative) std::snprintf(label, sizeof label, "error / lost (red line = 1)  max %.2f", largest);
    else std::snprintf(label, sizeof label, "error (Eq. 4)  max %.3g", largest);
    dl->AddText(ImVec2(x0 + 6, y_curve + 2), IM_COL32(255, 170, 110, 220), label);
  }

  // Review marks: a teal notch over each column holding a flagged frame, atop the status strip.
  for (int c = 0; c < columns; ++c) {
    const int a = first + int(std::floor(double(c) * span / columns));
    const int e = std::max(a + 1, first + int(std::floor(double(c + 1) * span / columns)));
    bool flagged = false;
    for (int fr = a; fr < e && fr < n && !flagged; ++fr) flagged = flagged_for_review(session_->record(fr));
    if (!flagged) continue;
    const float xm = (frame_x(a) + frame_x(e)) * 0.5f, w = std::max(3.0f, std::min(6.0f, per_frame * 0.5f));
    dl->AddTriangleFilled(ImVec2(xm - w, y_strip - 9), ImVec2(xm + w, y_strip - 9), ImVec2(xm, y_strip), kReviewColour);
  }

  // Ruler: a tick every "nice" number of frames.
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000})
    if (s * per_frame >= 60) {
      step = s;
      break;
    }
  for (int fr = (first / step) * step; fr < first + span; fr += step) {
    if (fr < first) continue;
    const float x = frame_x(fr);
    dl->AddLine(ImVec2(x, y_ruler), ImVec2(x, y_ruler + 4), IM_COL32(150, 150, 150, 255));
    char t[16];
    std::snprintf(t, sizeof t, "%d", fr);
    dl->AddText(ImVec2(x + 2, y_ruler + 1), IM_COL32(150, 150, 150, 255), t);
  }

  // The current frame, and a running job's range.
  if (job_) {
    const float a = frame_x(std::min(job_->from(), job_->to())), b = frame_x(std::max(job_->from(), job_->to()) + 1);
    dl->AddRect(ImVec2(a, y_curve), ImVec2(b, y_strip + strip), IM_COL32(120, 200, 255, 200), 0, 0, 1.5f);
  }
  const float xc = frame_x(cur + 0.5);
  dl->AddLine(ImVec2(xc, y_curve), ImVec2(xc, y_ruler), IM_COL32(255, 255, 255, 255), 2.0f);
  dl->AddTriangleFilled(ImVec2(xc - 5, y_curve), ImVec2(xc + 5, y_curve), ImVec2(xc, y_curve + 6),
                        IM_COL32(255, 255, 255, 255));
}

}  // namespace candide::gui
