#include "candide/synth/au_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "candide/geometry/projection.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {

namespace {

constexpr double kPi = 3.14159265358979323846;

const char* const kOption = "--truth-au-schedule";

// The free-unit index (into b's α) of `unit`, or an InputError.
int free_unit(const std::string& unit, const ShapeBasis& basis) {
  const auto idx = basis.model().find_animation_unit(unit);
  if (!idx) throw InputError(std::string(kOption) + " names an animation unit '" + unit + "' that the model does not have.");
  const auto& free = basis.unit_indices();
  const auto j = std::find(free.begin(), free.end(), *idx);
  if (j == free.end())
    throw InputError(std::string(kOption) + " names '" + unit + "', which is not free in this sequence (--au).");
  return static_cast<int>(j - free.begin());
}

}  // namespace

AuSchedule parse_au_schedule(const std::string& text, int frames) {
  AuSchedule out;
  const std::string wants = std::string(kOption) + " wants UNIT=VALUE@A:B,… (e.g. AUV11=0.7@400:460), got '" + text + "'.";
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const size_t eq = item.find('='), at = item.find('@');
    if (eq == std::string::npos || at == std::string::npos || at < eq) throw InputError(wants);
    const auto value = parse_double(trim(std::string_view(item).substr(eq + 1, at - eq - 1)));
    if (!value) throw InputError(wants);
    AuChange c;
    c.unit = std::string(trim(std::string_view(item).substr(0, eq)));
    c.value = *value;
    c.span = parse_frame_spans(item.substr(at + 1), kOption, frames).at(0);
    out.push_back(c);
  }
  if (out.empty() || text.back() == ',') throw InputError(wants);
  return out;
}

double au_change_weight(const FrameSpan& span, int f) {
  if (!span.contains(f)) return 0;
  const double length = span.end - span.begin;
  const double ramp = std::max(1.0, length / 4);
  const double from_edge = std::min(f - span.begin, span.end - 1 - f);  // 0 at the first and last frame
  if (from_edge >= ramp) return 1;
  return 0.5 * (1 - std::cos(kPi * from_edge / ramp));
}

void apply_au_schedule(const AuSchedule& schedule, const ShapeBasis& basis, const MotionRanges& ranges,
                       std::vector<Eigen::VectorXd>& trajectory) {
  if (schedule.empty() || trajectory.empty()) return;
  const int k = basis.free_count();
  const Eigen::VectorXd rest = trajectory[0].tail(k);  // frame 0's units, held
  for (Eigen::VectorXd& b : trajectory) b.tail(k) = rest;
  std::vector<std::vector<FrameSpan>> taken(static_cast<size_t>(k));
  for (const AuChange& c : schedule) {
    const int j = free_unit(c.unit, basis);
    const UnitRange r = basis.range(j);
    if (c.value < r.lo || c.value > r.hi) {
      char text[200];
      std::snprintf(text, sizeof text, "%s gives '%s' the value %g, outside its range [%g, %g].", kOption, c.unit.c_str(),
                    c.value, r.lo, r.hi);
      throw InputError(text);
    }
    for (const FrameSpan& s : taken[static_cast<size_t>(j)])
      if (s.begin < c.span.end && c.span.begin < s.end)
        throw InputError(std::string(kOption) + " gives '" + c.unit + "' two spans that overlap; give them apart.");
    taken[static_cast<size_t>(j)].push_back(c.span);
    const Eigen::Index p = kPoseParams + j;
    for (int f = c.span.begin; f < c.span.end && f < static_cast<int>(trajectory.size()); ++f)
      trajectory[static_cast<size_t>(f)][p] = rest[j] + (c.value - rest[j]) * au_change_weight(c.span, f);
    double steepest = 0;
    for (int f = std::max(1, c.span.begin); f <= c.span.end && f < static_cast<int>(trajectory.size()); ++f)
      steepest = std::max(steepest, std::abs(trajectory[static_cast<size_t>(f)][p] - trajectory[static_cast<size_t>(f - 1)][p]));
    if (steepest > ranges.max_step[p] + 1e-12) {
      char text[240];
      std::snprintf(text, sizeof text,
                    "%s changes '%s' by %.3f in one frame, past the motion profile's %.3f: give its span more frames.",
                    kOption, c.unit.c_str(), steepest, ranges.max_step[p]);
      throw InputError(text);
    }
  }
}

nlohmann::json au_schedule_json(const AuSchedule& schedule) {
  nlohmann::json out = nlohmann::json::array();
  for (const AuChange& c : schedule)
    out.push_back({{"unit", c.unit}, {"value", c.value}, {"frames", {c.span.begin, c.span.end}},
                   {"shape", "raised-cosine rise over the first quarter, held, fall over the last quarter"}});
  return out;
}

}  // namespace candide
