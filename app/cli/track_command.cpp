// `candide track`: fit the first frame of a range, then propagate frame by frame (engine/README.md,
// "Tracking") and write the per-frame table and/or a GUI project. Several media files are tracked
// by up to --jobs workers at once, one file each, each writing its own outputs; a file that fails
// is reported in one sentence and never stops the others. Ctrl+C stops cleanly and still writes
// what was tracked.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/track_job.h"
#include "candide/batch/work_list.h"
#include "candide/io/output_guard.h"
#include "candide/util/input_error.h"

namespace candide::cli {

namespace {

namespace fs = std::filesystem;

CancelToken g_interrupt;
extern "C" void on_interrupt(int) { g_interrupt.request(); }

// One media's output path: "{stem}" in the value is replaced by the media's stem; otherwise,
// with several media the value names a folder that gets STEM + ext, and with one media the
// value is the path itself (the single-file form, unchanged).
std::string output_for(const std::string& value, const std::string& media, bool several, const std::string& ext) {
  if (value.empty()) return value;
  const std::string stem = media_stem(media);
  const size_t at = value.find("{stem}");
  if (at != std::string::npos) return std::string(value).replace(at, 6, stem);
  if (!several) return value;
  return (fs::path(value) / (stem + ext)).string();
}

// The message of a failed file, as one sentence that names the file.
std::string failure_sentence(const std::string& media, const std::string& what) {
  std::string one_line = what;
  for (char& c : one_line)
    if (c == '\n' || c == '\r') c = ' ';
  if (one_line.find(media) != std::string::npos) return one_line;
  if (!one_line.empty()) one_line[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(one_line[0])));
  if (!one_line.empty() && one_line.back() != '.') one_line += '.';
  return "Tracking '" + media + "' failed: " + one_line;
}

void print_report(std::ostream& out, const TrackJobReport& r, const TrackJob& job, const std::string& prefix) {
  if (r.skipped) {
    out << prefix << "skipped: already tracked (" << (job.project.empty() ? job.csv : job.project) << ")\n";
    return;
  }
  const TrackReport& t = r.track;
  if (r.resumed_from >= 0) out << prefix << "resumed from saved frame " << r.resumed_from << "\n";
  char mean[96];
  std::snprintf(mean, sizeof mean, "mean %.2f ms per frame, %.0f evaluations per frame", t.mean_ms, t.mean_evaluations);
  out << prefix << "tracked " << t.tracked << " of " << r.range << " frames with " << r.adapter << ": " << t.stop_reason
      << "\n";
  out << prefix << mean << "\n";
  char counts[200];
  std::snprintf(counts, sizeof counts, "lost %d, redetected %d, flagged for review %d (review checks: %d, %.1f ms each)",
                t.lost, t.redetected, t.flagged, t.reviewed, t.review_ms);
  out << prefix << counts << "\n";
  if (t.unreadable > 0)
    out << prefix << "of the lost frames, " << t.unreadable << " could not be read and were skipped (their source says why)\n";
  if (!job.csv.empty()) out << prefix << "wrote " << job.csv << "\n";
  if (!job.project.empty()) out << prefix << "wrote " << job.project << " (saved " << r.project_saves << " times)\n";
}

struct TrackOptions {
  std::vector<std::string> media;
  std::string output, project, pts_dir, list;
  int jobs = 1, task = -1, tasks = -1;
  TrackSettings settings;
};

void add_track_options(CLI::App* cmd, TrackOptions& o) {
  cmd->add_option("MEDIA", o.media, "Video files or folders of images (several: see -o)");
  cmd->add_option("--list", o.list,
                  "A work list (one media path a line) instead of MEDIA; outputs are folders; implies --resume");
  cmd->add_option("--task", o.task, "With --list: take entries I, I+N, I+2N, … (0-based; default: Slurm's array task)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--tasks", o.tasks, "With --list: the number of tasks N sharing the list")->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", o.settings.resume,
                "Skip a media whose track had finished; go on from the last save of a part-saved project");
  o.settings.init.add_to(cmd, false);
  o.settings.tracker.add_to(cmd);
  cmd->add_option("--frames", o.settings.frames, "Frames A:B to track (A included, B not; default all)")
      ->capture_default_str();
  cmd->add_flag("--backward", o.settings.backward, "Start at frame B−1 and propagate toward A");
  cmd->add_flag("--stop-on-lost", o.settings.stop_on_lost,
                "End the track at a lost frame (default: re-detect on the next frames and resume)");
  cmd->add_flag("--skip-unreadable", o.settings.skip_unreadable,
                "A damaged image, or one of another size, inside the media becomes a lost frame (source "
                "unreadable or other-size) and the track goes on (default: an error naming the file)");
  cmd->add_option("--shape-frames", o.settings.shape_frames,
                  "With --detect and the landmark detector: fit the shape units to the 68 points of K frames "
                  "spread over the first 2 s (1: the start frame alone)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--review-every", o.settings.review_every,
                  "Compare the fit with the landmark detector every N frames (0: never)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--review-flag", o.settings.review_flag,
                  "Flag a frame for review when that distance (outer-eye-corner distances) is above this")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("-o,--output", o.output,
                  "Per-frame CSV to write; with several media a folder (FOLDER/STEM.csv) or a path with {stem}");
  cmd->add_option("--project", o.project,
                  "Also write (or update) this GUI project; with several media a folder or a path with {stem}");
  cmd->add_option("--save-every", o.settings.save_every, "Save the project every N tracked frames (and at the end)")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--pts-dir", o.pts_dir,
                  "Also write one .pts per fitted frame into this folder (several media: FOLDER/STEM/)");
  cmd->add_option("-j,--jobs", o.jobs, "Files tracked at once, one worker each")->check(CLI::Range(1, 64))->capture_default_str();
}

// With --list: this task's share of the list becomes the media, resumed. False (and a line
// saying so) when the share is empty. `task_label` prefixes the closing line.
bool take_list_share(TrackOptions& o, std::string& task_label) {
  const std::vector<std::string> all = read_work_list(o.list);
  // Over the whole list, so every task refuses alike before any does work.
  refuse_repeated_stems(all, "'" + o.list + "'");
  const TaskSlice t = task_slice(o.task, o.tasks);
  o.media = task_entries(all, t);
  o.settings.resume = true;
  task_label = "task " + std::to_string(t.index) + " of " + std::to_string(t.count) + ": ";
  if (!o.media.empty()) return true;
  std::cout << task_label << "no entries of the " << all.size() << " in '" << o.list << "'\n";
  return false;
}

// One job a media, its outputs named and checked before any work.
std::vector<TrackJob> plan_jobs(const TrackOptions& o, bool several) {
  std::vector<TrackJob> jobs;
  std::set<std::string> outputs;
  for (const auto& m : o.media) {
    TrackJob j{m, output_for(o.output, m, several, ".csv"), output_for(o.project, m, several, ".json"),
               output_for(o.pts_dir, m, several, "")};
    for (const std::string* out : {&j.csv, &j.project, &j.pts_dir})
      if (!out->empty() && !outputs.insert(fs::absolute(*out).lexically_normal().string()).second)
        throw InputError("Two media would write the same output '" + *out +
                         "'; give each its own name (or put {stem} in the output path).");
    // Outputs that cannot be written end the command at once, in one sentence, rather
    // than each file failing the same way (e.g. -o FILE/x names a folder below a file).
    check_outputs({{j.csv, "-o"}, {j.project, "--project"}}, {});
    if (!j.pts_dir.empty()) check_output(j.pts_dir, {}, "--pts-dir", OutputKind::folder);
    jobs.push_back(std::move(j));
  }
  return jobs;
}

// Several media (or a resumable list): up to --jobs workers, one file each; a file that fails
// is one sentence and never stops the others. Returns the exit code.
int run_several(const std::vector<TrackJob>& jobs, const TrackOptions& o, const std::string& task_label) {
  for (const auto& j : jobs)  // a folder that cannot be made fails that file's job, in its own sentence
    for (const std::string* out : {&j.csv, &j.project}) {
      std::error_code ec;
      if (!out->empty() && !fs::path(*out).parent_path().empty()) fs::create_directories(fs::path(*out).parent_path(), ec);
    }
  std::atomic<size_t> next{0};
  std::mutex print;
  std::vector<std::string> failed;
  bool any_cancelled = false;
  int skipped = 0, resumed = 0;
  auto worker = [&]() {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      const TrackJob& j = jobs[i];
      const std::string prefix = fs::path(j.media).filename().string() + ": ";
      try {
        const TrackJobReport r = run_track_job(j, o.settings, /*show_progress=*/false, &g_interrupt);
        std::lock_guard<std::mutex> lock(print);
        print_report(std::cout, r, j, prefix);
        any_cancelled = any_cancelled || r.track.cancelled;
        skipped += r.skipped ? 1 : 0;
        resumed += r.resumed_from >= 0 ? 1 : 0;
      } catch (const std::exception& e) {  // InputError, or a decoder's exception on a damaged file
        std::lock_guard<std::mutex> lock(print);
        std::cerr << "candide: " << failure_sentence(j.media, e.what()) << "\n";
        failed.push_back(j.media);
      }
    }
  };
  const int workers = std::min<int>(o.jobs, static_cast<int>(jobs.size()));
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  const size_t ok = jobs.size() - failed.size();
  std::cout << task_label << "tracked " << ok << " of " << jobs.size() << " files";
  if (skipped > 0 || resumed > 0)
    std::cout << " (" << skipped << " already done, " << resumed << " resumed)";
  if (!failed.empty()) {
    std::cout << "; failed:";
    for (const auto& f : failed) std::cout << " " << f;
  }
  std::cout << "\n";
  if (any_cancelled) return 130;
  return failed.empty() ? 0 : 1;
}

}  // namespace

Runner add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand(
      "track", "Fit videos (or image folders) frame by frame and write the per-frame CSV and/or a project.");
  add_track_options(cmd, *o);
  return [o]() {
    if (o->output.empty() && o->project.empty())
      throw InputError("Say where the fits go: -o FITS.csv, --project PROJECT.json, or both.");
    if (!o->list.empty() && !o->media.empty())
      throw InputError("Give media on the command line or --list, not both.");
    if (o->list.empty() && (o->task >= 0 || o->tasks >= 0)) throw InputError("--task and --tasks need --list.");
    if (o->list.empty() && o->media.empty()) throw InputError("Give the media to track (or --list VIDEOS.txt).");
    std::string task_label;
    if (!o->list.empty() && !take_list_share(*o, task_label)) return 0;
    // A list's outputs are folders even when the task's share is one entry.
    const bool several = o->media.size() > 1 || !o->list.empty();
    const std::vector<TrackJob> jobs = plan_jobs(*o, several);

    g_interrupt.reset();
    std::signal(SIGINT, on_interrupt);
    struct SignalRestore {
      ~SignalRestore() { std::signal(SIGINT, SIG_DFL); }
    } restore;

    if (!several && !o->settings.resume) {  // the single-file form: errors end the command as one sentence (main.cpp)
      const TrackJobReport r = run_track_job(jobs[0], o->settings, /*show_progress=*/true, &g_interrupt);
      print_report(std::cout, r, jobs[0], "");
      return r.track.cancelled ? 130 : 0;
    }
    return run_several(jobs, *o, task_label);
  };
}

}  // namespace candide::cli
