// `candide export`: a project's fitted frames as a training set another tool can read — the
// per-frame CSV, one iBUG .pts or menpo LJSON per frame, or the geometrically normalised
// textures (paper §2.2) as PNG beside their fit JSON. DIR/index.csv lists what was exported.
// Like every command's outputs (README, Reliability), the set is checked against the inputs
// (io/output_guard) and written whole beside DIR, moved into place only when complete
// (io/staged_output): an export that fails part-way leaves the previous set as it was.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/batch/work_list.h"
#include "candide/io/atomic_file.h"
#include "candide/io/output_guard.h"
#include "candide/io/staged_output.h"
#include "candide/io/fit_json.h"
#include "candide/io/frame_table.h"
#include "candide/io/shape_sidecar.h"
#include "candide/io/ljson_file.h"
#include "candide/io/project_file.h"
#include "candide/io/pts_file.h"
#include "candide/io/wfm_reader.h"
#include "candide/project/project_checks.h"
#include "candide/project/project_frames.h"
#include "candide/texture/normalized_image.h"
#include "candide/track/frame_source.h"
#include "candide/texture/gray_image.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide::cli {
namespace {

namespace fs = std::filesystem;

// Default: every frame that has a fit and is not lost. The word "unflagged" among the
// statuses leaves out the frames the review check flagged (track/review_check.h); alone it
// means the default statuses, unflagged.
std::set<FrameStatus> wanted_statuses(const std::string& text, bool& unflagged) {
  const std::set<FrameStatus> fitted = {FrameStatus::none, FrameStatus::key, FrameStatus::adapted,
                                        FrameStatus::propagated, FrameStatus::redetected};
  unflagged = false;
  if (text.empty()) return fitted;
  const std::set<FrameStatus> wanted = parse_statuses(text, "unflagged", &unflagged);
  return wanted.empty() ? fitted : wanted;  // "unflagged" alone: every fitted status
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

// The 8-bit picture of a raw (unnormalised) texture, 0 outside the mask.
cv::Mat texture_png(const NormalizedImage& image, const Eigen::VectorXf& raw) {
  cv::Mat grey;
  image.to_image(raw).convertTo(grey, CV_8U);  // rounds and saturates to 0…255
  return grey;
}

void write_png(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw InputError("Cannot encode the PNG '" + path + "'.");
  write_file_checked(path, std::string(bytes.begin(), bytes.end()));  // inside the stage: its commit syncs
}

struct ExportOptions {
  std::string project, format, status, frames, output, model, media;
  double review_flag = 0.08;  // with "unflagged": the review distance above which a frame is left out
};

// The projects a PROJECT argument names: itself; every *.json in it when it is a folder
// (the --project folder of a batch track); or, for a .txt file, one project path a line.
std::vector<std::string> projects_named(const std::string& arg) {
  std::error_code ec;
  std::vector<std::string> paths;
  if (fs::is_directory(arg, ec)) {
    for (const auto& e : fs::directory_iterator(arg, ec))
      if (e.is_regular_file(ec) && e.path().extension() == ".json" && e.path().filename().string()[0] != '.')
        paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) throw InputError("The folder '" + arg + "' holds no project (.json).");
  } else if (fs::path(arg).extension() == ".txt") {
    paths = read_work_list(arg);
  } else {
    paths.push_back(arg);
  }
  return paths;
}

// "No frame of … has …": the sentence for an export that finds nothing to write in `what`.
std::string nothing_to_export(const ExportOptions& o, const std::string& what) {
  return "No frame of " + what + " has " + (o.status.empty() ? std::string("a fit that is not lost") : "the status " + o.status) +
         (o.frames.empty() ? "" : " in --frames " + o.frames) + ".";
}

// What one project's export works from: the project, its model and basis (σ included), and
// the media the textures are sampled from (empty for the other formats). The model is held
// on the heap because the basis points to it.
struct ProjectExport {
  Project project;
  std::unique_ptr<const Model> model;
  ShapeBasis basis;
  std::string media;
};

// Loads and checks the project and its model, and refuses `shown` as the output when it is one
// of the inputs (an image folder filled with textures would be other media) before any frame
// is exported; `inputs` gets the files read.
ProjectExport open_project_export(const ExportOptions& o, const std::string& project_path, const std::string& shown,
                                  std::vector<std::string>& inputs) {
  Project project = load_project(project_path);
  std::string model_path = project_model_path(project_path, project, o.model, "");
  if (model_path.empty()) model_path = resolve_model_path("");
  check_project_model(project, project_path, model_path);
  auto model = std::make_unique<const Model>(read_model_file(model_path));
  std::string media = o.format != "textures" ? ""
                      : o.media.empty()      ? path_beside_project(project_path, project.media_path)
                                             : o.media;
  check_output(shown, {project_path, model_path, media}, "-o", OutputKind::folder);
  inputs.insert(inputs.end(), {project_path, model_path, media});
  TrackerSettings settings;
  apply_project_adapter(project.adapter, settings);
  ShapeBasis basis(*model, settings.free_units);
  basis.set_shape_parameters(shape_parameters_of(project.sigma, *model, project_path));
  return {std::move(project), std::move(model), std::move(basis), std::move(media)};
}

// The project's frames that --status, --frames and "unflagged" choose, in frame order.
std::vector<const ProjectFrame*> chosen_frames(const ExportOptions& o, const Project& project) {
  bool unflagged = false;
  const std::set<FrameStatus> wanted = wanted_statuses(o.status, unflagged);
  FrameRange range;
  if (!o.frames.empty()) range = clip(parse_frame_range(o.frames), project.media_frame_count > 0 ? project.media_frame_count : -1);
  std::vector<const ProjectFrame*> chosen;
  for (const auto& f : project.frames)
    if (f.has_fit && wanted.count(f.status) && f.frame >= range.begin && (range.end < 0 || f.frame < range.end) &&
        !(unflagged && f.review > o.review_flag))
      chosen.push_back(&f);
  return chosen;
}

// Where each format's files go and how index.csv names them: `dir` (with its '/'), `video`
// leading each index row and `prefix` before each file (both empty for a single project).
struct ExportTarget {
  std::string dir, video, prefix;
  std::string& index;
};

// Frames done per second since `started`, for the progress bar.
double rate_since(std::chrono::steady_clock::time_point started, int done) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return s > 0 ? done / s : 0.0;
}

void export_csv(const ProjectExport& pe, const std::vector<const ProjectFrame*>& chosen, const ExportTarget& t) {
  FrameTable table;
  table.au_codes = pe.basis.unit_codes();
  for (const ProjectFrame* f : chosen) {
    table.rows.push_back(record_from_project_frame(*f, pe.basis));
    t.index += index_row(t.video, *f, t.prefix + "fits.csv");
  }
  write_frame_table(t.dir + "fits.csv", table, pe.basis);
  write_shape_sidecar(t.dir + "fits.csv", pe.basis.shape_parameters(), *pe.model);
}

// One .pts (`pts`) or LJSON file a frame, of its projected vertices.
void export_landmark_files(const ProjectExport& pe, const std::vector<const ProjectFrame*>& chosen, bool pts,
                           const ExportTarget& t) {
  const auto started = std::chrono::steady_clock::now();
  ProgressBar bar("exporting");
  for (size_t k = 0; k < chosen.size(); ++k) {
    const ProjectFrame& f = *chosen[k];
    const Eigen::Matrix2Xd vertices = project_parameters(fit_to_parameters(f.fit, pe.basis), pe.basis);
    const std::string name = frame_file_name(f.frame, pts ? ".pts" : ".ljson");
    if (pts)
      write_pts(t.dir + name, vertices);
    else
      write_ljson(t.dir + name, candide_ljson(*pe.model, vertices));
    t.index += index_row(t.video, f, t.prefix + name);
    bar.update(int(k + 1), int(chosen.size()), rate_since(started, int(k + 1)));
  }
}

// The mask once, then per frame its normalised texture (PNG) beside its fit (JSON).
void export_textures(const ProjectExport& pe, const std::string& project_path,
                     const std::vector<const ProjectFrame*>& chosen, const ExportTarget& t) {
  const auto started = std::chrono::steady_clock::now();
  auto source = open_frame_source(pe.media);
  check_project_media(pe.project, project_path, pe.media, source->frame_count(), media_content_hash(pe.media));
  const NormalizedImage image(*pe.model);
  // The mask once, so a reader knows which pixels of every texture carry the face.
  Eigen::VectorXf ones = Eigen::VectorXf::Constant(image.pixel_count(), 255.0f);
  write_png(t.dir + "mask.png", texture_png(image, ones));
  Eigen::VectorXf raw(image.pixel_count());
  cv::Mat bgr;
  ProgressBar bar("exporting textures");
  for (size_t k = 0; k < chosen.size(); ++k) {
    const ProjectFrame& f = *chosen[k];
    if (!source->read(f.frame, bgr)) throw InputError(frame_read_failure(*source, f.frame));
    const Eigen::VectorXd b = fit_to_parameters(f.fit, pe.basis);
    image.sample(to_gray(bgr), project_parameters(b, pe.basis), raw.data());
    const std::string png = frame_file_name(f.frame, ".png"), json = frame_file_name(f.frame, ".json");
    write_png(t.dir + png, texture_png(image, raw));
    write_fit_file(t.dir + json, parameters_to_fit(b, pe.basis));
    t.index += index_row(t.video, f, t.prefix + png + "," + t.prefix + json);
    bar.update(int(k + 1), int(chosen.size()), rate_since(started, int(k + 1)));
  }
}

// Exports one project's chosen frames into `folder` (made when missing; inside the stage),
// which becomes `shown` once the set is committed, naming files in index rows with `prefix`
// before them and `video` as the first column (both empty for a single project). Returns the
// frames written; `index` gets their rows and `inputs` the files the project read from.
size_t export_project(const ExportOptions& o, const std::string& project_path, const std::string& folder,
                      const std::string& shown, const std::string& video, const std::string& prefix, std::string& index,
                      bool allow_empty, std::vector<std::string>& inputs) {
  const ProjectExport pe = open_project_export(o, project_path, shown, inputs);
  const std::vector<const ProjectFrame*> chosen = chosen_frames(o, pe.project);
  if (chosen.empty() && allow_empty) return 0;
  if (chosen.empty()) throw InputError(nothing_to_export(o, "the project '" + project_path + "'"));

  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) throw InputError("Cannot create the output folder '" + shown + "'.");
  const ExportTarget target{folder + "/", video, prefix, index};
  if (o.format == "csv")
    export_csv(pe, chosen, target);
  else if (o.format == "pts" || o.format == "ljson")
    export_landmark_files(pe, chosen, o.format == "pts", target);
  else
    export_textures(pe, project_path, chosen, target);
  return chosen.size();
}

}  // namespace

Runner add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Export a project's fitted frames: per-frame CSV, .pts, LJSON or normalised textures.");
  cmd->add_option("PROJECT", o->project, "Project file (.json), a folder of projects (PROJ/ of a batch track) or a .txt list of them")->required();
  cmd->add_option("--format", o->format, "csv | pts (1-based, as menpo and eos read them) | ljson (menpo v2) | textures (PNG + fit JSON)")
      ->required()
      ->check(CLI::IsMember({"csv", "pts", "ljson", "textures"}));
  cmd->add_option("--status", o->status,
                  "Frames to export by status, comma-separated (default: every fitted frame not lost); the word "
                  "unflagged leaves out frames flagged for review");
  cmd->add_option("--review-flag", o->review_flag, "With unflagged: the review distance above which a frame is flagged")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "Only frames A:B (A included, B not)");
  cmd->add_option("--model", o->model, "Candide-3 .wfm file (default: the project's, else $CANDIDE_MODEL or assets/)");
  cmd->add_option("--media", o->media, "textures: the video or image folder, when it moved since the project was saved");
  cmd->add_option("-o,--output", o->output, "Folder to write")->required();
  return [o]() {
    const std::vector<std::string> projects = projects_named(o->project);
    std::vector<std::string> inputs = {o->project, o->model, o->media};
    inputs.insert(inputs.end(), projects.begin(), projects.end());
    check_output(o->output, inputs, "-o", OutputKind::folder);
    StagedOutput stage(o->output, OutputKind::folder);
    const std::string staged = fs::path(stage.path()).parent_path().string();  // without the '/'
    const bool set_of_many = projects.size() > 1 || fs::is_directory(o->project) || fs::path(o->project).extension() == ".txt";
    std::string index = set_of_many ? "video,frame,status,source,error,file" : "frame,status,source,error,file";
    index += o->format == "textures" ? ",fit\n" : "\n";
    size_t written = 0;
    if (!set_of_many) {
      written = export_project(*o, projects[0], staged, o->output, "", "", index, false, inputs);
    } else {
      // One training set: each video's files in SET/STEM/, one index.csv over all.
      if (!o->media.empty()) throw InputError("--media names one video; it cannot go with a folder or list of projects.");
      refuse_repeated_stems(projects, "'" + o->project + "'");
      for (const std::string& p : projects) {
        const std::string stem = media_stem(p);
        const size_t n = export_project(*o, p, staged + "/" + stem, (fs::path(o->output) / stem).string(), stem,
                                        stem + "/", index, true, inputs);
        std::cout << stem << ": " << n << (n == 1 ? " frame" : " frames") << "\n";
        written += n;
      }
      if (written == 0)
        throw InputError(nothing_to_export(*o, "the " + std::to_string(projects.size()) + " projects in '" + o->project + "'"));
    }
    write_file_checked(stage.path() + "index.csv", index);
    stage.commit(inputs);  // every place it writes checked against `inputs` first
    std::cout << "exported " << written << (written == 1 ? " frame" : " frames");
    if (set_of_many) std::cout << " of " << projects.size() << " projects";
    std::cout << " as " << o->format << " to " << o->output << " (index.csv lists them)\n";
    return 0;
  };
}

}  // namespace candide::cli
