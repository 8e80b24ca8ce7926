#include "candide/export/training_set.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "candide/export/set_landmarks.h"
#include "candide/geometry/fit.h"
#include "candide/io/atomic_file.h"
#include "candide/io/codecs_module.h"
#include "candide/io/fit_json.h"
#include "candide/io/output_guard.h"
#include "candide/io/shape_sidecar.h"
#include "candide/project/project_checks.h"
#include "candide/project/project_frames.h"
#include "candide/texture/gray_image.h"
#include "candide/texture/normalized_image.h"
#include "candide/track/frame_source.h"
#include "candide/track/tracking_models.h"
#include "candide/util/input_error.h"

namespace candide {

namespace fs = std::filesystem;

namespace {

// The project's basis: its free units and its σ, as the project was tracked with.
ShapeBasis project_basis(const ExportSource& s) {
  TrackerSettings settings;
  apply_project_adapter(s.project->adapter, settings);
  ShapeBasis basis(*s.model, settings.free_units);
  basis.set_shape_parameters(shape_parameters_of(s.project->sigma, *s.model, s.project_path));
  return basis;
}

// One row of index.csv; `error` empty when the frame was not scored. `video` (a set made of
// several projects) leads the row when not empty.
std::string index_row(const std::string& video, const ProjectFrame& f, const std::string& files) {
  std::string error;
  if (std::isfinite(f.error)) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", f.error);
    error = buf;
  }
  return (video.empty() ? "" : video + ",") + std::to_string(f.frame) + "," + to_string(f.status) + "," + to_string(f.source) +
         "," + error + "," + files + "\n";
}

void write_image(const std::string& path, const cv::Mat& image, int jpeg_quality) {
  std::vector<uchar> bytes;
  const bool jpeg = jpeg_quality > 0;
  const std::vector<int> params = jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, jpeg_quality} : std::vector<int>{};
  if (!codecs_module().encode_image(jpeg ? ".jpg" : ".png", image, params, bytes)) throw InputError("Cannot encode the image '" + path + "'.");
  write_file_checked(path, std::string(bytes.begin(), bytes.end()));  // inside the stage: its commit syncs
}

// The 8-bit picture of a raw (unnormalised) texture, 0 outside the mask.
cv::Mat texture_picture(const NormalizedImage& image, const Eigen::VectorXf& raw) {
  cv::Mat grey;
  image.to_image(raw).convertTo(grey, CV_8U);  // rounds and saturates to 0…255
  return grey;
}

// The media opened for reading frames, checked to be the project's.
std::unique_ptr<FrameSource> open_project_media(const ExportSource& s) {
  auto source = open_frame_source(s.media);
  check_project_media(*s.project, s.project_path, s.media, source->frame_count(), media_content_hash(s.media));
  return source;
}

void read_frame(FrameSource& source, int frame, cv::Mat& bgr) {
  if (!source.read(frame, bgr)) throw InputError(frame_read_failure(source, frame));
}

}  // namespace

ExportFormat export_format_from_string(const std::string& text) {
  if (text == "csv") return ExportFormat::csv;
  if (text == "pts") return ExportFormat::pts;
  if (text == "ljson") return ExportFormat::ljson;
  if (text == "textures") return ExportFormat::textures;
  throw InputError("--format wants csv, pts, ljson or textures, got '" + text + "'.");
}

const char* to_string(ExportFormat format) {
  switch (format) {
    case ExportFormat::csv: return "csv";
    case ExportFormat::pts: return "pts";
    case ExportFormat::ljson: return "ljson";
    case ExportFormat::textures: return "textures";
  }
  return "?";
}

// Where one project's files go: `dir` (with its '/'), `video` leading each index row and
// `prefix` before each file (both empty for a single project).
struct TrainingSetExport::Target {
  std::string dir, video, prefix;
};

TrainingSetExport::TrainingSetExport(const std::string& output, const ExportSettings& settings, bool several,
                                     std::vector<std::string> inputs)
    : output_(output), settings_(settings), several_(several), inputs_(std::move(inputs)) {
  if (settings_.jpeg_quality < 0 || settings_.jpeg_quality > 100)
    throw InputError("The JPEG quality must be from 1 to 100 (0 writes PNG), not " + std::to_string(settings_.jpeg_quality) + ".");
  check_output(output_, inputs_, "-o", OutputKind::folder);
  stage_ = std::make_unique<StagedOutput>(output_, OutputKind::folder);
  staged_ = fs::path(stage_->path()).parent_path().string();
  index_ = several_ ? "video,frame,status,source,error,file" : "frame,status,source,error,file";
  const bool landmarks = settings_.format == ExportFormat::pts || settings_.format == ExportFormat::ljson;
  if (settings_.format == ExportFormat::textures) index_ += ",fit";
  if (landmarks && settings_.images) index_ += ",image";
  index_ += "\n";
}

TrainingSetExport::~TrainingSetExport() = default;

size_t TrainingSetExport::add(const ExportSource& source, const std::string& stem, const ExportProgress& progress) {
  const std::string shown = several_ ? (fs::path(output_) / stem).string() : output_;
  const std::vector<const ProjectFrame*> chosen = chosen_frames(*source.project, settings_.choice);
  const bool reads_media = settings_.format == ExportFormat::textures ||
                           (settings_.images && settings_.format != ExportFormat::csv);
  // Refused before any frame is exported: an image folder filled with the set would be other media.
  check_output(shown, {source.project_path, source.model_path, reads_media ? source.media : ""}, "-o", OutputKind::folder);
  inputs_.insert(inputs_.end(), {source.project_path, source.model_path, reads_media ? source.media : ""});
  if (chosen.empty()) return 0;
  if (!point_set_) point_set_ = std::make_unique<const PointSet>(make_point_set(*source.model, settings_.points));

  const std::string folder = several_ ? staged_ + "/" + stem : staged_;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) throw InputError("Cannot create the output folder '" + shown + "'.");
  const Target target{folder + "/", several_ ? stem : "", several_ ? stem + "/" : ""};
  if (settings_.format == ExportFormat::csv) {
    const ShapeBasis basis = project_basis(source);
    FrameTable table;
    table.au_codes = basis.unit_codes();
    for (const ProjectFrame* f : chosen) {
      table.rows.push_back(record_from_project_frame(*f, basis));
      index_ += index_row(target.video, *f, target.prefix + "fits.csv");
    }
    write_frame_table_with_shape(target.dir + "fits.csv", table, basis);
    if (progress.report) progress.report(int(chosen.size()), int(chosen.size()));
  } else if (settings_.format == ExportFormat::textures) {
    export_textures(source, chosen, target, progress);
  } else {
    export_landmarks(source, chosen, target, progress);
  }
  return chosen.size();
}

void TrainingSetExport::export_landmarks(const ExportSource& source, const std::vector<const ProjectFrame*>& chosen,
                                         const Target& t, const ExportProgress& progress) {
  const ShapeBasis basis = project_basis(source);
  const LandmarkFormat format = settings_.format == ExportFormat::pts ? LandmarkFormat::pts : LandmarkFormat::ljson;
  std::unique_ptr<FrameSource> media = settings_.images ? open_project_media(source) : nullptr;
  const std::string image_extension = settings_.jpeg_quality > 0 ? ".jpg" : ".png";
  cv::Mat bgr;
  each_frame(chosen, t, progress, [&](const ProjectFrame& f) {
    const Eigen::Matrix2Xd vertices = project_parameters(fit_to_parameters(f.fit, basis), basis);
    const std::string name = frame_file_name(f.frame, landmark_extension(format));
    write_set_landmarks(t.dir + name, *point_set_, vertices, format);
    std::string files = t.prefix + name;
    if (media) {
      const std::string image = frame_file_name(f.frame, image_extension);
      read_frame(*media, f.frame, bgr);
      write_image(t.dir + image, bgr, settings_.jpeg_quality);
      files += "," + t.prefix + image;
    }
    return files;
  });
}

void TrainingSetExport::export_textures(const ExportSource& source, const std::vector<const ProjectFrame*>& chosen,
                                        const Target& t, const ExportProgress& progress) {
  const ShapeBasis basis = project_basis(source);
  auto media = open_project_media(source);
  const NormalizedImage image(*source.model);
  for (const char* sub : {"textures", "fits"}) fs::create_directories(t.dir + sub);
  // The mask once for the set, beside the textures, so a reader knows which pixels of every
  // texture carry the face (and a folder import of textures/ finds one image a frame).
  const std::string mask = staged_ + "/mask.png";
  if (!fs::exists(mask)) {
    const Eigen::VectorXf ones = Eigen::VectorXf::Constant(image.pixel_count(), 255.0f);
    write_image(mask, texture_picture(image, ones), 0);
  }
  Eigen::VectorXf raw(image.pixel_count());
  cv::Mat bgr;
  each_frame(chosen, t, progress, [&](const ProjectFrame& f) {
    read_frame(*media, f.frame, bgr);
    const Eigen::VectorXd b = fit_to_parameters(f.fit, basis);
    image.sample(to_gray(bgr), project_parameters(b, basis), raw.data());
    const std::string png = "textures/" + frame_file_name(f.frame, ".png"), json = "fits/" + frame_file_name(f.frame, ".json");
    write_image(t.dir + png, texture_picture(image, raw), 0);
    write_fit_file(t.dir + json, parameters_to_fit(b, basis));
    return t.prefix + png + "," + t.prefix + json;
  });
}

void TrainingSetExport::each_frame(const std::vector<const ProjectFrame*>& chosen, const Target& t,
                                   const ExportProgress& progress,
                                   const std::function<std::string(const ProjectFrame&)>& write) {
  for (size_t k = 0; k < chosen.size(); ++k) {
    if (candide::cancelled(progress.cancel)) {
      cancelled_ = true;
      return;
    }
    index_ += index_row(t.video, *chosen[k], write(*chosen[k]));
    if (progress.report) progress.report(int(k + 1), int(chosen.size()));
  }
}

void TrainingSetExport::commit() {
  if (cancelled_) throw InputError("The export to '" + output_ + "' was cancelled; nothing was written.");
  const std::string dir = staged_ + "/";
  write_file_checked(dir + "index.csv", index_);
  const bool landmarks = settings_.format == ExportFormat::pts || settings_.format == ExportFormat::ljson;
  if (landmarks && point_set_) {
    write_file_checked(dir + "points.csv", point_set_table(*point_set_));
    if (!point_set_->triangles.empty()) write_file_checked(dir + "triangles.txt", point_set_triangles(*point_set_));
  }
  stage_->commit(inputs_);  // every place it writes checked against the inputs first
}

}  // namespace candide
