#include "candide/track/better_fit.h"

#include <cmath>

namespace candide {

namespace {

bool tracked(FrameStatus s) {
  return s == FrameStatus::adapted || s == FrameStatus::propagated || s == FrameStatus::redetected;
}

}  // namespace

bool keeps_existing_fit(const FrameRecord& existing, const FrameRecord& incoming) {
  if (!tracked(existing.status)) return false;
  const double old_error = relative_error(existing);
  if (!std::isfinite(old_error)) return false;
  if (incoming.status == FrameStatus::lost) return true;
  const double new_error = relative_error(incoming);
  return !std::isfinite(new_error) || old_error < new_error;
}

}  // namespace candide
