// A track runs on the threads we start and no others (util/serial_library_loops.h): the main
// thread and the decode-ahead thread. OpenCV's own pool, woken by its loops on every frame
// (the grey conversion, Lucas–Kanade, pyramids), would add a worker that spins between them;
// the test counts the child's threads in /proc while it tracks with the decoupled adapter,
// the one that calls OpenCV most.
#include <dirent.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "test_support.h"

namespace candide::test {
namespace {

// Threads of process `pid` now (the entries of /proc/PID/task), 0 once it is gone.
int threads_of(pid_t pid) {
  DIR* d = opendir(("/proc/" + std::to_string(pid) + "/task").c_str());
  if (!d) return 0;
  int n = 0;
  while (const dirent* e = readdir(d)) n += e->d_name[0] != '.';
  closedir(d);
  return n;
}

TEST(TrackThreads, ATrackRunsOnTheMainAndTheDecodeAheadThreadOnly) {
  const std::string out = temp_dir("track_threads") + "/t.csv";
  const pid_t pid = spawn_candide({"track", std::string(CANDIDE_ASSETS_DIR) + "/media/cap13_edit2.mp4", "--detect",
                                   "--method", "decoupled", "--frames", "0:100", "-o", out});
  ASSERT_GT(pid, 0);
  int most = 0, status = 0;
  // Until the child exits (an exited child not yet reaped keeps only its main thread).
  while (waitpid(pid, &status, WNOHANG) == 0) {
    most = std::max(most, threads_of(pid));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_GE(most, 2) << "the watch never saw the decode-ahead thread, so it did not watch the track";
  EXPECT_LE(most, 2) << "threads beyond the main and the decode-ahead one";
}

}  // namespace
}  // namespace candide::test
