#include "candide/core/frame_record.h"

#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide {

const char* to_string(FrameStatus s) {
  switch (s) {
    case FrameStatus::none: return "none";
    case FrameStatus::key: return "key";
    case FrameStatus::adapted: return "adapted";
    case FrameStatus::propagated: return "propagated";
    case FrameStatus::lost: return "lost";
    case FrameStatus::redetected: return "redetected";
  }
  return "none";
}

std::optional<FrameStatus> parse_frame_status(std::string_view s) {
  for (FrameStatus v : {FrameStatus::none, FrameStatus::key, FrameStatus::adapted, FrameStatus::propagated,
                        FrameStatus::lost, FrameStatus::redetected})
    if (s == to_string(v)) return v;
  return std::nullopt;
}

FrameStatus frame_status_from_string(const std::string& s) {
  if (const std::optional<FrameStatus> v = parse_frame_status(s)) return *v;
  throw InputError("'" + to_utf8(s.substr(0, 40)) + "' is not a frame status (key, adapted, propagated, lost, redetected, none).");
}

}  // namespace candide
