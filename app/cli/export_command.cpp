// `candide export`: a project's fitted frames as a training set another tool can read, by the
// engine's one export path (engine/candide/export/training_set.h, which the GUI's Export
// dialog calls too): the per-frame CSV, one iBUG .pts or menpo LJSON per frame with the
// frame's image beside it, or the geometrically normalised textures (paper §2.2). Like every
// command's outputs (README, Reliability), the set is checked against the inputs and written
// whole beside DIR, moved into place only when complete.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/batch/work_list.h"
#include "candide/export/training_set.h"
#include "candide/io/project_file.h"
#include "candide/io/wfm_reader.h"
#include "candide/project/project_checks.h"
#include "candide/util/input_error.h"

namespace candide::cli {
namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string project, format, points = "meshed", status, frames, output, model, media;
  double review_flag = 0.08;  // with "unflagged": the review distance above which a frame is left out
  bool no_images = false;
  int jpeg_quality = 0;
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

// What the settings say, from the options; the frame range is each project's (clipped to its media).
ExportSettings export_settings(const ExportOptions& o) {
  ExportSettings s;
  s.format = export_format_from_string(o.format);
  s.points = point_set_kind_from_string(o.points);
  s.images = !o.no_images;
  s.jpeg_quality = o.jpeg_quality;
  s.choice.review_flag = o.review_flag;
  choose_statuses(o.status, s.choice);
  return s;
}

// Frames done per second since `started`, for the progress bar.
double rate_since(std::chrono::steady_clock::time_point started, int done) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return s > 0 ? done / s : 0.0;
}

// Loads one project and its model, and adds its chosen frames to the set.
size_t export_project(const ExportOptions& o, TrainingSetExport& set, const std::string& project_path, const std::string& stem) {
  const Project project = load_project(project_path);
  if (!o.frames.empty())  // refuses a range that starts past this project's media (the set's range is unclipped)
    clip(parse_frame_range(o.frames), project.media_frame_count > 0 ? project.media_frame_count : -1);
  std::string model_path = project_model_path(project_path, project, o.model, "");
  if (model_path.empty()) model_path = resolve_model_path("");
  check_project_model(project, project_path, model_path);
  const Model model = read_model_file(model_path);
  const std::string media = o.media.empty() ? path_beside_project(project_path, project.media_path) : o.media;
  const auto started = std::chrono::steady_clock::now();
  ProgressBar bar(o.format == "textures" ? "exporting textures" : "exporting");
  ExportProgress progress;
  progress.report = [&](int done, int total) { bar.update(done, total, rate_since(started, done)); };
  return set.add({project_path, &project, &model, model_path, media}, stem, progress);
}

}  // namespace

Runner add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Export a project's fitted frames: per-frame CSV, .pts or LJSON with the frames' images, or normalised textures.");
  cmd->add_option("PROJECT", o->project, "Project file (.json), a folder of projects (PROJ/ of a batch track) or a .txt list of them")->required();
  cmd->add_option("--format", o->format,
                  "csv | pts (1-based, as menpo and eos read them) | ljson (menpo v3) | textures (textures/ PNG, fits/ JSON)")
      ->required()
      ->check(CLI::IsMember({"csv", "pts", "ljson", "textures"}));
  cmd->add_option("--points", o->points,
                  "pts, ljson: meshed (the 104 vertices on triangles) | all (the 113 vertices) | ibug68 (the 68 iBUG points)")
      ->check(CLI::IsMember({"meshed", "all", "ibug68"}))
      ->capture_default_str();
  cmd->add_flag("--no-images", o->no_images, "pts, ljson: leave out the frames' images (written beside each landmark file by default)");
  cmd->add_option("--jpeg-quality", o->jpeg_quality, "pts, ljson: the frames' images as JPEG of this quality (default: lossless PNG)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--status", o->status,
                  "Frames to export by status, comma-separated (default: every fitted frame not lost); the word "
                  "unflagged leaves out frames flagged for review");
  cmd->add_option("--review-flag", o->review_flag, "With unflagged: the review distance above which a frame is flagged")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "Only frames A:B (A included, B not; the video's numbers, from 0)");
  cmd->add_option("--model", o->model, "Candide-3 .wfm file (default: the project's, else $CANDIDE_MODEL or assets/)");
  cmd->add_option("--media", o->media, "The video or image folder the images and textures come from, when it moved since the project was saved");
  cmd->add_option("-o,--output", o->output, "Folder to write")->required();
  return [o]() {
    const std::vector<std::string> projects = projects_named(o->project);
    std::vector<std::string> inputs = {o->project, o->model, o->media};
    inputs.insert(inputs.end(), projects.begin(), projects.end());
    ExportSettings settings = export_settings(*o);
    const bool several = projects.size() > 1 || fs::is_directory(o->project) || fs::path(o->project).extension() == ".txt";
    if (several && !o->media.empty()) throw InputError("--media names one video; it cannot go with a folder or list of projects.");
    if (!o->frames.empty()) {
      const FrameRange range = parse_frame_range(o->frames);  // clipped per project below
      settings.choice.begin = range.begin;
      settings.choice.end = range.end;
    }
    TrainingSetExport set(o->output, settings, several, inputs);
    size_t written = 0;
    if (!several) {
      written = export_project(*o, set, projects[0], "");
      if (written == 0) throw InputError(nothing_to_export(*o, "the project '" + projects[0] + "'"));
    } else {
      // One training set: each video's files in SET/STEM/, one index.csv over all.
      refuse_repeated_stems(projects, "'" + o->project + "'");
      for (const std::string& p : projects) {
        const std::string stem = media_stem(p);
        const size_t n = export_project(*o, set, p, stem);
        std::cout << stem << ": " << n << (n == 1 ? " frame" : " frames") << "\n";
        written += n;
      }
      if (written == 0)
        throw InputError(nothing_to_export(*o, "the " + std::to_string(projects.size()) + " projects in '" + o->project + "'"));
    }
    set.commit();
    std::cout << "exported " << written << (written == 1 ? " frame" : " frames");
    if (several) std::cout << " of " << projects.size() << " projects";
    std::cout << " as " << o->format << " to " << o->output << " (index.csv lists them)\n";
    return 0;
  };
}

}  // namespace candide::cli
