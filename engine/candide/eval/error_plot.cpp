#include "candide/eval/error_plot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "candide/io/atomic_file.h"

extern char** environ;

namespace candide {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A gnuplot single-quoted string: only the quote itself needs escaping (doubled).
std::string gnuplot_string(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// One block per method (gnuplot's `index`), separated by two blank lines; columns: frame,
// vertex_px, then the parameters of b in order (column 3 + i for parameter i).
std::string data_file(const std::vector<MethodRun>& runs) {
  std::string out;
  char buf[40];
  for (const MethodRun& run : runs) {
    out += std::string("# ") + to_string(run.method) + "\n";
    for (const FrameErrors& e : run.errors) {
      out += std::to_string(e.frame);
      std::snprintf(buf, sizeof buf, "\t%.6g", e.vertex_px);
      out += buf;
      for (int i = 0; i < e.abs_error.size(); ++i) {
        std::snprintf(buf, sizeof buf, "\t%.6g", e.abs_error[i]);
        out += buf;
      }
      out += "\n";
    }
    out += "\n\n";
  }
  return out;
}

// The paper draws the AAM solid, the exhaustive search dashed, the decoupled dash-dotted.
int dash_type(Method method) {
  switch (method) {
    case Method::aam: return 1;
    case Method::exhaustive: return 2;
    case Method::decoupled: return 4;
  }
  return 1;
}

std::string plot_command(const std::vector<MethodRun>& runs, const std::string& data, int column) {
  std::string cmd = "plot ";
  for (size_t k = 0; k < runs.size(); ++k) {
    if (k) cmd += ", \\\n     ";
    cmd += (k ? std::string("''") : gnuplot_string(data)) + " index " + std::to_string(k) + " using 1:" + std::to_string(column) +
           " with lines lw 1.5 dt " + std::to_string(dash_type(runs[k].method)) + " title " + gnuplot_string(to_string(runs[k].method));
  }
  return cmd + "\n";
}

std::string script(const std::string& dir, const std::vector<MethodRun>& runs, const Model& model,
                   const std::vector<std::string>& au_codes, const std::string& title) {
  const std::string data = dir + "/figure_data.tsv";
  std::string s = "# Drawn by candide eval; redraw with: gnuplot figures.gp\n";
  s += "set terminal pngcairo noenhanced size 1200,860\n";
  s += "set output " + gnuplot_string(dir + "/figure6.png") + "\n";
  s += "set datafile separator '\\t'\nset key top right\nset grid\nset xlabel 'frame'\nset yrange [0:*]\n";
  s += "set multiplot layout 2,2 title " + gnuplot_string("Adaptation errors: " + title) + "\n";
  const char* axes[3] = {"x (pitch)", "y (yaw)", "z (roll)"};
  for (int i = 0; i < 3; ++i) {
    s += "set title " + gnuplot_string(std::string("rotation about ") + axes[i]) + "\nset ylabel 'absolute error (degrees)'\n";
    s += plot_command(runs, data, 3 + i);
  }
  const int brow = eyebrow_raiser_parameter(model, au_codes);
  if (brow >= 0) {
    const std::string code = au_codes[brow - 6];
    std::string name = code;
    if (auto idx = model.find_animation_unit(code)) name = model.animation_units[*idx].name + " (" + code + ")";
    s += "set title " + gnuplot_string(name) + "\nset ylabel 'absolute error (unit value)'\n";
    s += plot_command(runs, data, 3 + brow);
  }
  s += "unset multiplot\n";
  s += "set terminal pngcairo noenhanced size 1000,420\n";
  s += "set output " + gnuplot_string(dir + "/vertex_error.png") + "\n";
  s += "set title " + gnuplot_string("Mean vertex error: " + title) + "\nset ylabel 'pixels'\n";
  s += plot_command(runs, data, 2);
  s += "unset output\n";
  return s;
}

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

int eyebrow_raiser_parameter(const Model& model, const std::vector<std::string>& au_codes) {
  for (size_t j = 0; j < au_codes.size(); ++j)
    if (auto idx = model.find_animation_unit(au_codes[j]))
      if (lower(model.animation_units[*idx].name).find("brow raiser") != std::string::npos) return 6 + int(j);
  return au_codes.empty() ? -1 : 6;
}

PlotOutcome plot_error_curves(const std::string& dir, const std::vector<MethodRun>& runs, const Model& model,
                              const std::vector<std::string>& au_codes, const std::string& title,
                              const std::string& gnuplot) {
  PlotOutcome out;
  const std::string abs_dir = std::filesystem::absolute(dir).string();
  write_file_atomically(abs_dir + "/figure_data.tsv", data_file(runs));
  write_file_atomically(abs_dir + "/figures.gp", script(abs_dir, runs, model, au_codes, title));
  const std::string log = abs_dir + "/gnuplot.log";
  const int rc = run_program(gnuplot, abs_dir + "/figures.gp", log);
  if (rc == -ENOENT) {
    out.note = "gnuplot ('" + gnuplot + "') is not installed, so no figure was drawn (on Debian: apt-get install gnuplot-nox).";
    return out;
  }
  if (rc != 0) {
    out.note = "gnuplot ('" + gnuplot + "') failed (" + (rc < 0 ? std::string(std::strerror(-rc)) : "exit " + std::to_string(rc)) +
               "), so no figure was drawn; its messages are in '" + log + "'.";
    return out;
  }
  for (const char* name : {"figure6.png", "vertex_error.png"})
    if (is_png(abs_dir + "/" + name)) out.figures.push_back(name);
  if (out.figures.size() != 2) out.note = "gnuplot ran but did not write both figures; its messages are in '" + log + "'.";
  return out;
}

}  // namespace candide
