// `candide fit-shape MEDIA --landmarks DIR|A.pts,B.pts… -o FIT.json`: the person's shape
// units from the landmarks of several frames at once (engine/candide/fit/shape_from_landmarks.h):
// one σ for all of them, each frame its own pose and AUs. FIT.json is the first file's fit
// with that σ, so `candide track MEDIA --init FIT.json --frames N:` tracks the person from
// there; --fits-dir writes every file's fit.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "candide/fit/landmark_start.h"
#include "candide/io/fit_json.h"
#include "candide/io/ljson_file.h"
#include "candide/io/wfm_reader.h"
#include "candide/track/frame_source.h"
#include "candide/util/input_error.h"
#include "candide/util/text.h"

namespace candide::cli {

namespace {

namespace fs = std::filesystem;

// A folder: its .pts and .ljson files in name order; otherwise a comma-separated list.
std::vector<std::string> landmark_paths(const std::string& value) {
  std::vector<std::string> paths;
  if (fs::is_directory(value)) {
    for (const auto& e : fs::directory_iterator(value)) {
      const std::string p = e.path().string();
      if (e.is_regular_file() && (e.path().extension() == ".pts" || is_ljson_path(p))) paths.push_back(p);
    }
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) throw InputError("The folder '" + value + "' has no .pts or .ljson file.");
    return paths;
  }
  std::stringstream in(value);
  for (std::string p; std::getline(in, p, ',');)
    if (!trim(p).empty()) paths.emplace_back(trim(p));
  if (paths.empty()) throw InputError("--landmarks names no file.");
  return paths;
}

// The frame a landmark file is of: the last run of digits in its name (frame_000123.pts →
// 123, as `track --pts-dir` and `export` name them), or -1.
int frame_of(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  int end = static_cast<int>(stem.size());
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  int begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  if (begin == end || end - begin > 9) return -1;
  return std::stoi(stem.substr(begin, end - begin));
}

}  // namespace

Runner add_fit_shape_command(CLI::App& app) {
  struct Options {
    std::string media, landmarks, output, fits_dir, model, units;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "fit-shape", "Fit the person's shape units to the landmarks of several frames at once (one shape, a pose and AUs per frame).");
  cmd->add_option("MEDIA", o->media, "The video or image folder the landmarks are of")->required();
  cmd->add_option("--landmarks", o->landmarks,
                  "A folder of .pts/.ljson files (one per frame, the frame number in the name) or a comma-separated list; "
                  "all 113 Candide vertices or all 68 iBUG points (68 fit every shape unit but 'Cheeks z')")
      ->required();
  cmd->add_option("-o,--output", o->output, "Fit JSON to write: the first file's fit with the fitted shape units")->required();
  cmd->add_option("--fits-dir", o->fits_dir, "Also write every file's fit as DIR/STEM.json");
  cmd->add_option("--model", o->model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  cmd->add_option("--au", o->units, "Free animation units, comma-separated (default: the paper's six)");
  return [o]() {
    const std::vector<std::string> paths = landmark_paths(o->landmarks);
    auto source = open_frame_source(o->media);  // one sentence for media that do not open
    const int frame_count = source->frame_count();
    for (const auto& p : paths) {
      const int f = frame_of(p);
      if (frame_count >= 0 && f >= frame_count)
        throw InputError("The landmark file '" + p + "' is of frame " + std::to_string(f) + ", beyond the end of '" +
                         o->media + "' (" + std::to_string(frame_count) + " frames).");
    }
    const Model model = read_model_file(resolve_model_path(o->model));
    TrackerOptions units;  // only for its parsing of --au
    units.units = o->units;
    const ShapeBasis basis(model, units.settings().free_units);
    const LandmarkStart start = start_from_landmark_files(basis, paths, ShapeMode::fit);
    for (const std::string& w : start.warnings) std::cerr << "candide: warning: " << w << "\n";

    write_fit_file(o->output, start.fits.front());
    if (!o->fits_dir.empty()) {
      fs::create_directories(o->fits_dir);
      for (size_t i = 0; i < paths.size(); ++i)
        write_fit_file((fs::path(o->fits_dir) / (fs::path(paths[i]).stem().string() + ".json")).string(), start.fits[i]);
    }
    std::printf("fitted one shape to %zu frames: RMS %.3f px over their points\n", paths.size(), start.rms);
    for (size_t j = 0; j < model.shape_units.size(); ++j) {
      const bool solved = std::find(start.solved_units.begin(), start.solved_units.end(), int(j)) != start.solved_units.end();
      std::printf("  %-26s %+.4f%s\n", model.shape_units[j].name.c_str(), start.sigma[int(j)],
                  solved ? "" : "  (not seen by these points: kept)");
    }
    const int first = frame_of(paths.front());
    std::cout << "wrote " << o->output;
    if (!o->fits_dir.empty()) std::cout << " and " << paths.size() << " fits in " << o->fits_dir;
    std::cout << "\n";
    if (first >= 0)
      std::cout << "track from it: candide track " << o->media << " --init " << o->output << " --frames " << first << ": -o FITS.csv\n";
    return 0;
  };
}

}  // namespace candide::cli
