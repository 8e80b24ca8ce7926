#include "candide/synth/synthetic_sequence.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "candide/core/parameter_names.h"
#include "candide/geometry/fit.h"
#include "candide/geometry/projection.h"
#include "candide/io/atomic_file.h"
#include "candide/io/image_file.h"
#include "candide/io/staged_output.h"
#include "candide/synth/cpu_face_renderer.h"
#include "candide/util/input_error.h"

namespace candide {

namespace fs = std::filesystem;

namespace {

double since_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json ranges_json(const MotionRanges& r, const ShapeBasis& basis) {
  nlohmann::json out = nlohmann::json::object();
  const auto names = parameter_names(basis.unit_codes());
  for (size_t j = 0; j < names.size(); ++j) {
    nlohmann::json e = {{"lo", r.lo[j]}, {"hi", r.hi[j]}};
    e["max_step"] = std::isfinite(r.max_step[j]) ? nlohmann::json(r.max_step[j]) : nlohmann::json(nullptr);
    out[names[j]] = e;
  }
  return out;
}

}  // namespace

double blurred_background_sigma(cv::Size size) { return 0.04 * std::hypot(size.width, size.height); }

cv::Mat blurred_background(const cv::Mat& photo) {
  cv::Mat out;
  cv::GaussianBlur(photo, out, cv::Size(0, 0), blurred_background_sigma(photo.size()));
  return out;
}

std::string synthetic_frame_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", frame);
  return name;
}

FrameTable truth_table(const std::vector<Eigen::VectorXd>& trajectory, const ShapeBasis& basis) {
  FrameTable table;
  table.au_codes = basis.unit_codes();
  table.rows.reserve(trajectory.size());
  for (size_t f = 0; f < trajectory.size(); ++f) {
    FrameRecord r;
    r.frame = static_cast<int>(f);
    r.status = FrameStatus::key;  // the truth is as certain as a person's fit
    r.source = RecordSource::synth;
    r.b = trajectory[f];
    table.rows.push_back(std::move(r));
  }
  return table;
}

void render_synthetic_frame(const Eigen::VectorXd& b, const ShapeBasis& basis, const cv::Mat& background,
                            FaceRenderer& renderer, cv::Mat& out) {
  const Eigen::VectorXd g = basis.shape(b.tail(basis.free_count()));
  const Pose pose = pose_of(b);
  renderer.render(project(pose, g), vertex_depths(pose, g), background, out);
}

SequenceTimes write_synthetic_sequence(const std::string& dir, const SynthSettings& settings, const ShapeBasis& basis,
                                       const Eigen::VectorXd& start, const cv::Mat& background, FaceRenderer& renderer,
                                       const nlohmann::json& settings_json,
                                       const std::function<void(int, int)>& progress) {
  if (settings.frames < 1)
    throw InputError("--frames " + std::to_string(settings.frames) + " makes no sequence: give at least 1 frame.");
  const MotionRanges ranges = motion_ranges(settings.motion, start, basis, background.size(), settings.rotation);
  const std::vector<Eigen::VectorXd> trajectory =
      make_trajectory(settings.motion, start, ranges, settings.frames, settings.seed);
  const FrameTable truth = truth_table(trajectory, basis);

  // Written whole beside `dir` and moved into place at the end: an earlier sequence there
  // stays as it was until this one is complete, and a failure leaves it untouched.
  StagedOutput stage(dir, OutputKind::folder);
  const fs::path root(stage.path()), frames_dir = root / "frames";
  std::error_code ec;
  fs::create_directories(frames_dir, ec);
  if (ec) throw InputError("Cannot create the folder '" + (fs::path(dir) / "frames").string() + "': " + ec.message() + ".");

  SequenceTimes times;
  const std::vector<int> png_options = {cv::IMWRITE_PNG_COMPRESSION, 1};  // fast; the files are scratch data
  cv::Mat frame;
  for (int f = 0; f < settings.frames; ++f) {
    auto t0 = std::chrono::steady_clock::now();
    render_synthetic_frame(trajectory[f], basis, background, renderer, frame);
    times.render_ms += since_ms(t0);
    t0 = std::chrono::steady_clock::now();
    degrade_frame(settings.degradation, f, settings.seed, frame);
    times.degrade_ms += since_ms(t0);
    t0 = std::chrono::steady_clock::now();
    const std::string path = (frames_dir / synthetic_frame_name(f)).string();
    write_image_file(path, frame, "the frame", png_options, /*durable=*/false);  // the commit syncs them
    times.write_ms += since_ms(t0);
    if (progress) progress(f + 1, settings.frames);
  }

  write_frame_table((root / "truth.csv").string(), truth, basis);

  nlohmann::json j = settings_json;
  j["image"] = settings.image;
  j["fit"] = settings.fit;
  j["frames"] = settings.frames;
  j["seed"] = settings.seed;
  j["motion"] = to_string(settings.motion);
  j["rotation_centre"] = settings.rotation.centre
                             ? nlohmann::json(std::vector<double>(settings.rotation.centre->data(), settings.rotation.centre->data() + 3))
                             : nlohmann::json("frame 0's rotation");
  j["rotation_half_range"] = std::vector<double>(settings.rotation.half.data(), settings.rotation.half.data() + 3);
  j["noise"] = settings.degradation.noise_sigma;
  j["blur"] = settings.degradation.blur_sigma;
  j["lighting"] = settings.degradation.lighting_amplitude;
  j["lighting_period"] = settings.degradation.lighting_period;
  if (settings.background.empty())
    j["background"] = "the image blurred with sigma " + std::to_string(blurred_background_sigma(background.size())) + " px";
  else
    j["background"] = settings.background;
  j["image_size"] = {background.cols, background.rows};
  j["au_codes"] = basis.unit_codes();
  std::vector<std::string> names;
  for (int idx : basis.unit_indices()) names.push_back(basis.model().animation_units[idx].name);
  j["au_names"] = names;
  nlohmann::json su = nlohmann::json::object();
  const Eigen::VectorXd& sigma = basis.shape_parameters();
  for (int k = 0; k < sigma.size(); ++k)
    if (sigma[k] != 0) su[basis.model().shape_units[k].name] = sigma[k];
  j["su"] = su;
  j["ranges"] = ranges_json(ranges, basis);
  j["renderer"] = renderer.description();
  j["texture"] = {{"image", settings.image},
                  {"fit", settings.fit},
                  {"how", "the photo itself: each mesh triangle, at the fit's projected vertices in the photo, "
                          "is mapped affinely onto the triangle's place in the frame, sampled bilinearly, "
                          "in colour; hidden surfaces removed by a z-buffer"}};
  j["frame_files"] = "frames/%06d.png";
  j["truth"] = "truth.csv";
  write_file_checked((root / "synth.json").string(), j.dump(2) + "\n");
  stage.commit();
  return times;
}

}  // namespace candide
