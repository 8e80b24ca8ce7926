#include "candide/eval/error_plot.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "candide/io/atomic_file.h"

namespace candide {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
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
  const std::string abs_dir = std::filesystem::absolute(dir).string();
  write_file_atomically(abs_dir + "/figure_data.tsv", data_file(runs));
  write_file_atomically(abs_dir + "/figures.gp", script(abs_dir, runs, model, au_codes, title));
  return run_gnuplot(abs_dir, "figures.gp", {"figure6.png", "vertex_error.png"}, gnuplot);
}

}  // namespace candide
