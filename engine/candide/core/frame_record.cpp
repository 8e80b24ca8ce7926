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
  // Every value in turn (redetected is the enum's last): to_string's switch is the one list.
  for (int i = 0; i <= int(FrameStatus::redetected); ++i)
    if (s == to_string(FrameStatus(i))) return FrameStatus(i);
  return std::nullopt;
}

FrameStatus frame_status_from_string(const std::string& s) {
  if (const std::optional<FrameStatus> v = parse_frame_status(s)) return *v;
  throw InputError("'" + to_utf8(s.substr(0, 40)) + "' is not a frame status (key, adapted, propagated, lost, redetected, none).");
}

const char* to_string(RecordSource s) {
  switch (s) {
    case RecordSource::none: return "";
    case RecordSource::person: return "person";
    case RecordSource::landmarks: return "landmarks";
    case RecordSource::dlib68: return "dlib68";
    case RecordSource::haar: return "haar";
    case RecordSource::detect: return "detect";
    case RecordSource::truth: return "truth";
    case RecordSource::synth: return "synth";
    case RecordSource::aam: return "aam";
    case RecordSource::exhaustive: return "exhaustive";
    case RecordSource::decoupled: return "decoupled";
    case RecordSource::redetect: return "redetect";
    case RecordSource::unreadable: return "unreadable";
    case RecordSource::other_size: return "other-size";
  }
  return "";
}

std::optional<RecordSource> parse_record_source(std::string_view s) {
  // other_size is the enum's last: a value added after it must move this bound too.
  for (int i = 0; i <= int(RecordSource::other_size); ++i)
    if (s == to_string(RecordSource(i))) return RecordSource(i);
  return std::nullopt;
}

RecordSource record_source_of(Method m) {
  switch (m) {
    case Method::aam: return RecordSource::aam;
    case Method::exhaustive: return RecordSource::exhaustive;
    case Method::decoupled: return RecordSource::decoupled;
  }
  return RecordSource::none;
}

}  // namespace candide
