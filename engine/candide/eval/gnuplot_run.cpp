#include "candide/eval/gnuplot_run.h"

#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

extern char** environ;

namespace candide {

namespace {

// Runs `program script` with its output to `log`; returns the exit status, or −errno
// when it could not be started.
int run_program(const std::string& program, const std::string& script_path, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string arg0 = program, arg1 = script_path;
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -rc;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -errno;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool is_png(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char head[8] = {};
  const size_t got = std::fread(head, 1, 8, f);
  std::fclose(f);
  static const unsigned char magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return got == 8 && std::memcmp(head, magic, 8) == 0;
}

}  // namespace

std::string gnuplot_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);  // only the quote is escaped (doubled)
  return out + "'";
}

PlotOutcome run_gnuplot(const std::string& dir, const std::string& script, const std::vector<std::string>& figures,
                        const std::string& gnuplot) {
  PlotOutcome out;
  const std::string log = dir + "/gnuplot.log";
  const int rc = run_program(gnuplot, dir + "/" + script, log);
  if (rc == -ENOENT) {
    out.note = "gnuplot ('" + gnuplot + "') is not installed, so no figure was drawn (on Debian: apt-get install gnuplot-nox).";
    return out;
  }
  if (rc != 0) {
    out.note = "gnuplot ('" + gnuplot + "') failed (" + (rc < 0 ? std::string(std::strerror(-rc)) : "exit " + std::to_string(rc)) +
               "), so no figure was drawn; its messages are in '" + log + "'.";
    return out;
  }
  for (const std::string& name : figures)
    if (is_png(dir + "/" + name)) out.figures.push_back(name);
  if (out.figures.size() != figures.size())
    out.note = "gnuplot ran but did not write every figure; its messages are in '" + log + "'.";
  return out;
}

}  // namespace candide
