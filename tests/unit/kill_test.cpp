// Saving survives SIGKILL: `candide track --project P.json --save-every 1` and a headless GUI
// session that propagates and saves are killed many times, each kill tied to an event of the
// run (a save half-written, the N-th save seen, N drawn from a seeded generator),
// and every time the project on disk opens intact, holds a prefix of fitted frames, and
// holds no fewer frames than the last complete save seen before the kill.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <random>
#include <thread>

#include "candide/io/project_file.h"
#include "test_support.h"
#include "candide/util/input_error.h"

namespace candide {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string media(const std::string& name) { return std::string(CANDIDE_ASSETS_DIR) + "/media/" + name; }

// Watches project files while a child runs: the largest frame count of any complete save
// it could open, per file. A save is complete once its rename has happened, so whatever the
// watcher opens is a save the kill must not lose. It also counts the saves it noticed (each
// rename puts a new inode under the name; a fast run of saves may be counted as fewer).
class SaveWatcher {
 public:
  explicit SaveWatcher(std::vector<std::string> paths)
      : paths_(std::move(paths)), best_(paths_.size()), saves_(paths_.size()) {
    std::vector<ino_t> inode(paths_.size(), 0);  // 0: absent before the run
    for (size_t i = 0; i < paths_.size(); ++i) {
      struct stat st {};
      if (stat(paths_[i].c_str(), &st) == 0) inode[i] = st.st_ino;
    }
    thread_ = std::thread([this, inode]() mutable {
      while (!stop_) {
        for (size_t i = 0; i < paths_.size(); ++i) {
          struct stat st {};
          if (stat(paths_[i].c_str(), &st) != 0) continue;
          if (st.st_ino != inode[i]) {
            ++saves_[i];
            inode[i] = st.st_ino;
          }
          try {
            const int n = static_cast<int>(load_project(paths_[i]).frames.size());
            best_[i] = std::max(best_[i].load(), n);
          } catch (const InputError& e) {
            torn_ = e.what();  // a half-written project seen under its real name
          }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  ~SaveWatcher() { finish(); }
  void finish() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  int best(size_t i) const { return best_[i]; }
  int saves_seen(size_t i) const { return saves_[i]; }
  const std::string& torn() const { return torn_; }

 private:
  std::vector<std::string> paths_;
  std::vector<std::atomic<int>> best_;
  std::vector<std::atomic<int>> saves_;
  std::atomic<bool> stop_{false};
  std::string torn_;
  std::thread thread_;
};

// Runs the child to completion and returns its wall time in seconds (and its exit status).
double run_to_end(const std::vector<std::string>& args, int& exit_code) {
  const auto t0 = Clock::now();
  const pid_t pid = test::spawn_candide(args);
  int status = 0;
  waitpid(pid, &status, 0);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Starts the child and kills it with SIGKILL `jitter` seconds after `event()` first holds
// (or gives up when the child ends first, or after `timeout` seconds); returns whether the
// kill landed while it ran. The kills are tied to what the child did (a save seen, a save
// half-written), never to the clock, so they land mid-run however slow the machine is
// (ASan, a loaded CI); the jitter, up to 10 ms, only spreads them around that event.
bool run_and_kill_when(const std::vector<std::string>& args, const std::function<bool()>& event, double jitter,
                       double timeout) {
  const pid_t pid = test::spawn_candide(args);
  EXPECT_GT(pid, 0);
  const auto give_up = Clock::now() + std::chrono::duration<double>(timeout);
  int status = 0;
  while (!event()) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (Clock::now() > give_up) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(jitter));
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// After `watcher` has noticed `saves` saves of its file `i`.
std::function<bool()> after_saves(const SaveWatcher& watcher, int saves, size_t i = 0) {
  return [&watcher, saves, i] { return watcher.saves_seen(i) >= saves; };
}

// While a save of `path` is half-written: its temporary file (io/atomic_file) is in the folder.
std::function<bool()> during_a_save_of(const std::string& path) {
  const fs::path p(path);
  const std::string prefix = "." + p.filename().string() + ".tmp";
  return [dir = p.parent_path(), prefix] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
    return false;
  };
}

// The project's frames are 0, 1, …, n−1, each with a finite fit.
void expect_prefix_of_fits(const Project& p, const std::string& what) {
  for (size_t i = 0; i < p.frames.size(); ++i) {
    const ProjectFrame& f = p.frames[i];
    ASSERT_EQ(f.frame, static_cast<int>(i)) << what << ": not a prefix";
    ASSERT_NE(f.status, FrameStatus::none) << what;
    ASSERT_GT(f.fit.pose.scale, 0) << what;
    ASSERT_TRUE(std::isfinite(f.fit.pose.tx) && std::isfinite(f.fit.pose.ty)) << what;
  }
}

TEST(KillDuringSave, TrackProjectSurvivesSigkill) {
  const std::string dir = test::temp_dir("kill_track");
  const std::string ref = dir + "/reference.json", path = dir + "/p.json";
  auto args = [&](const std::string& project) {
    return std::vector<std::string>{"track", media("franck.mp4"), "--detect", "--method", "aam", "--frames", "0:150",
                                    "--project", project, "--save-every", "1"};
  };
  int code = -1;
  double full = 0;
  int reference_saves = 0;
  {
    SaveWatcher watcher({ref});
    full = run_to_end(args(ref), code);
    watcher.finish();
    reference_saves = watcher.saves_seen(0);
  }
  ASSERT_EQ(code, 0);
  const Project reference = load_project(ref);
  ASSERT_EQ(reference.frames.size(), 150u);
  ASSERT_GE(reference_saves, 5) << "a run with --save-every 1 saves many times";

  std::mt19937 rng(20261213);
  // Two kills while a save is half-written (its temporary file seen: the first saves); the
  // others after a random number of the saves a watcher notices, plus up to 10 ms, so that
  // they land anywhere in the run, inside saves and between them.
  std::uniform_int_distribution<int> saves_before_kill(1, std::max(1, reference_saves * 2 / 3));
  std::uniform_real_distribution<double> jitter(0.0, 0.010);
  int kills = 0, floor_frames = 0;
  for (int trial = 0; trial < 14; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    SaveWatcher watcher({path});
    const double d = jitter(rng);
    if (trial < 2)
      kills += run_and_kill_when(args(path), during_a_save_of(path), 0, 5 * full + 30);
    else
      kills += run_and_kill_when(args(path), after_saves(watcher, saves_before_kill(rng)), d, 5 * full + 30);
    watcher.finish();
    EXPECT_EQ(watcher.torn(), "") << "a reader saw a torn project";
    const int seen = std::max(floor_frames, watcher.best(0));
    if (seen == 0 && !fs::exists(path)) continue;  // killed before the first save ever
    // The project itself must open: a rename is atomic, so there is never a moment without it.
    Project p;
    ASSERT_NO_THROW(p = load_project(path)) << "after a kill (trial " << trial << ", " << d << " s)";
    expect_prefix_of_fits(p, "p.json");
    EXPECT_GE(static_cast<int>(p.frames.size()), seen) << "lost a complete save (trial " << trial << ", " << d << " s)";
    // The track is deterministic, so every saved fit is the reference's.
    for (size_t i = 0; i < p.frames.size(); ++i) {
      ASSERT_EQ(p.frames[i].source, reference.frames[i].source) << i;
      ASSERT_NEAR(p.frames[i].fit.pose.tx, reference.frames[i].fit.pose.tx, 1e-9) << i;
      ASSERT_NEAR(p.frames[i].fit.pose.scale, reference.frames[i].fit.pose.scale, 1e-9) << i;
    }
    if (fs::exists(path + ".bak")) {
      Project bak;
      ASSERT_NO_THROW(bak = load_project(path + ".bak"));
      expect_prefix_of_fits(bak, "p.json.bak");
    }
    // Each run updates the same project, whose earlier frames it keeps: never fewer.
    floor_frames = static_cast<int>(p.frames.size());
  }
  EXPECT_GE(kills, 11) << "the runs killed after saves should have been killed mid-way";
  EXPECT_GT(floor_frames, 0);
}

// kill_propagate.json: auto-fit frame 0, save, then three runs of "Propagate →" over the GUI's
// default range of 50 frames, each followed by a save of project.json.
constexpr int kGuiFramesPerRun = 50;

TEST(KillDuringSave, GuiPropagationSurvivesSigkill) {
  CANDIDE_SKIP_WITHOUT_GUI();
  const std::string script = std::string(CANDIDE_ASSETS_DIR) + "/gui/kill_propagate.json";
  auto args = [&](const std::string& out) {
    return std::vector<std::string>{"gui", "--headless", "--script", script, "--out", out, media("franck.mp4")};
  };
  const std::string ref_dir = test::temp_dir("kill_gui_reference");
  int code = -1;
  const double full = run_to_end(args(ref_dir), code);
  ASSERT_EQ(code, 0);
  const Project reference = load_project(ref_dir + "/project.json");
  const size_t final_frames = reference.frames.size();
  ASSERT_EQ(final_frames, 1u + 3 * kGuiFramesPerRun) << "the script auto-fits and propagates three runs";

  // Trial 0: killed while the GUI's first save of project.json is half-written; trial 1: after
  // its second (the first propagation's). Trials 2–4: killed just after the first autosave a
  // watcher notices, which the GUI writes while the first run is still going (every 25 frames
  // handed back); so the autosave left on disk must hold that run's frames so far.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> jitter(0.0, 0.010);
  int kills = 0, mid_run_kills = 0;
  for (int trial = 0; trial < 5; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const std::string out = test::temp_dir("kill_gui_" + std::to_string(trial));
    // The autosave first: after_saves(watcher, 1, 0) counts the saves of file 0.
    const std::vector<std::string> files = {out + "/project.autosave.json", out + "/project.json"};
    SaveWatcher watcher(files);
    const bool after_autosave = trial >= 2;
    const double d = jitter(rng);
    const std::function<bool()> event = trial == 0   ? during_a_save_of(files[1])
                                        : trial == 1 ? after_saves(watcher, 2, 1)
                                                     : after_saves(watcher, 1, 0);
    const bool killed = run_and_kill_when(args(out), event, d, 5 * full + 30);
    kills += killed;
    watcher.finish();
    EXPECT_EQ(watcher.torn(), "") << "a reader saw a torn project";
    for (size_t i = 0; i < files.size(); ++i) {
      if (!fs::exists(files[i])) {
        EXPECT_EQ(watcher.best(i), 0) << files[i] << " was seen, then vanished";
        continue;
      }
      Project p;
      ASSERT_NO_THROW(p = load_project(files[i])) << files[i] << " after a kill at " << d << " s";
      expect_prefix_of_fits(p, files[i]);
      EXPECT_GE(static_cast<int>(p.frames.size()), watcher.best(i)) << files[i] << ": lost a complete save";
    }
    if (!after_autosave) continue;
    ASSERT_TRUE(killed) << "the run ended before its first autosave was seen";
    ++mid_run_kills;
    ASSERT_TRUE(fs::exists(files[0])) << "killed after an autosave, yet there is none";
    const Project saved = load_project(files[0]);
    const int n = static_cast<int>(saved.frames.size());
    EXPECT_GT(n, 1) << "the autosave holds no propagated frame";
    EXPECT_LT(n, 1 + kGuiFramesPerRun) << "the first autosave came only when the first run had ended, not during it";
    // Propagation is deterministic: every autosaved fit is the reference run's.
    for (int f = 1; f < n && f < static_cast<int>(final_frames); ++f) {
      EXPECT_EQ(saved.frames[f].status, FrameStatus::propagated) << "frame " << f;
      ASSERT_NEAR(saved.frames[f].fit.pose.tx, reference.frames[f].fit.pose.tx, 1e-9) << "frame " << f;
      ASSERT_NEAR(saved.frames[f].fit.pose.scale, reference.frames[f].fit.pose.scale, 1e-9) << "frame " << f;
    }
  }
  EXPECT_EQ(mid_run_kills, 3);
  EXPECT_GE(kills, 4);
}

}  // namespace
}  // namespace candide
