#include "bench_fixtures.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "candide/adapt/face_detector.h"
#include "candide/geometry/fit.h"
#include "candide/texture/gray_image.h"
#include "candide/track/propagation.h"
#include "candide/track/tracking_models.h"
#include "candide/track/tracking_setup.h"

namespace candide::bench {

double resident_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::getline(in, key);
  }
  return 0;
}

std::optional<int> track_from_face_box(const Model& model, FrameSource& source, std::vector<FrameRecord>& frames) {
  TrackingModels models(model, TrackerSettings{});
  cv::Mat bgr;
  source.read(0, bgr);
  const cv::Mat gray = to_gray(bgr);
  const auto face = detect_face(bgr);
  if (!face) return std::nullopt;
  const Eigen::VectorXd b = fit_to_parameters(initial_fit_from_detection(model, *face), models.basis);
  const AcceptedFrames start{{0}, {gray}, {b}};
  train_if_untrained(models, start);
  TrackingSetup setup(models, start);
  frames[0].b = b;
  frames[0].status = FrameStatus::adapted;
  PropagationContext ctx = setup.context(source);
  const PropagationSummary s = propagate(ctx, frames, 0, static_cast<int>(frames.size()) - 1);
  return s.adapted + 1;
}

Project tracked_project(int frames, const std::vector<std::string>& units) {
  Project q;
  q.media_path = "/data/long_video.mp4";
  q.media_frame_count = frames;
  q.media_hash = "sha256-1mib:" + std::string(64, 'c') + ":123456789";
  q.model_path = "/data/candide3.wfm";
  q.frames.resize(frames);
  for (int f = 0; f < frames; ++f) {
    ProjectFrame& pf = q.frames[f];
    pf.frame = f;
    pf.status = f % 500 == 0 ? FrameStatus::key : FrameStatus::propagated;
    pf.source = f % 500 == 0 ? RecordSource::person : RecordSource::exhaustive;
    pf.error = 100 + 25 * std::sin(f * 0.01);
    pf.fit.pose = Pose{3 * std::sin(f * 0.003), 5 * std::cos(f * 0.002), 0.7 * std::sin(f * 0.011),
                       180 + 20 * std::sin(f * 0.001), 144 + 9 * std::cos(f * 0.0017), 95 + 4 * std::sin(f * 0.0007)};
    for (size_t u = 0; u < units.size(); ++u) pf.fit.au[units[u]] = 0.3 * std::sin(f * 0.01 + double(u));
  }
  return q;
}

std::string bench_folder(const std::string& stem) {
  const auto dir = std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace candide::bench
