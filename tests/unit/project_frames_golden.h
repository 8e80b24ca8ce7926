#pragma once
// Two projects whose frames' bytes are kept in tests/data/project/: every frame field set
// (each status and source, numbers of all their digits, 0 where allowed), and every field
// unknown that may be (error null, no review or lost threshold, a lost frame without a fit).
// The files are what main's writer wrote for these projects before the frame's fields were
// described once (io/project_frame_fields.h), so a codec walking that description must
// write the same bytes. Plain member assignments only, so that the writer of that commit
// compiled this too.
#include <cmath>
#include <limits>
#include <string>

#include "candide/io/project_file.h"

namespace candide::test {

inline Project golden_header() {
  Project p;
  p.media_path = "/data/clip.mp4";
  p.media_frame_count = 40;
  p.media_hash = "sha256-1mib:abc:123";
  p.model_path = "/data/candide3.wfm";
  p.model_sha256 = std::string(64, 'c');
  p.sigma["Head height"] = 0.0625;
  return p;
}

inline Fit golden_fit(int k) {
  Fit fit;
  fit.pose.rx = 3 * std::sin(k * 0.3);
  fit.pose.ry = -5e-7 * k;
  fit.pose.rz = 0.1 * k;
  fit.pose.tx = 180 + 1.0 / 3 * k;
  fit.pose.ty = 144.5 - k;
  fit.pose.scale = 95 + 1e-9 * k;
  fit.au["Jaw drop"] = 0.3 * std::sin(k);
  if (k % 2) fit.au["Lip stretcher"] = -0.125;
  return fit;
}

inline Project golden_every_field() {
  Project p = golden_header();
  const FrameStatus statuses[] = {FrameStatus::key, FrameStatus::adapted, FrameStatus::propagated, FrameStatus::lost,
                                  FrameStatus::redetected};
  for (int k = 0; k < 14; ++k) {  // every source, "" to "other-size"
    ProjectFrame f;
    f.frame = 2 * k + 1;
    f.status = statuses[k % 5];
    f.source = static_cast<RecordSource>(k);
    f.error = k == 2 ? 0.0 : 1234.5 / 7 * (k + 1);
    f.review = k == 3 ? 0.0 : 0.01 / 3 * (k + 1);
    f.lost_threshold = 2e3 / 3 + k;
    f.fit = golden_fit(k);
    p.frames.push_back(f);
  }
  return p;
}

inline Project golden_unknowns() {
  Project p = golden_header();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 6; ++k) {
    ProjectFrame f;
    f.frame = 2 * k;
    f.status = k % 2 ? FrameStatus::lost : FrameStatus::propagated;
    f.source = k % 2 ? (k == 1 ? RecordSource::redetect : RecordSource::unreadable) : RecordSource::dlib68;
    f.error = k % 3 ? nan : 17.25;  // null
    f.review = k == 4 ? 0.5 : nan;  // left out
    f.lost_threshold = k == 2 ? 40.0 : nan;
    if (k % 2) {
      f.has_fit = false;  // a lost frame the track gave no fit: "fit": null
    } else {
      f.fit = golden_fit(k);
    }
    p.frames.push_back(f);
  }
  return p;
}

}  // namespace candide::test
