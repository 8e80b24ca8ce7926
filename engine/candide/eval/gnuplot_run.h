#pragma once
// Drawing a report's figures with gnuplot (Debian's gnuplot-nox): a script written beside the
// figures is run, so a figure can be redrawn or restyled with `gnuplot SCRIPT` alone. A missing
// or failing gnuplot is not an error: the outcome's note says so, and the tables are still
// written.
#include <string>
#include <vector>

namespace candide {

struct PlotOutcome {
  std::vector<std::string> figures;  // file names written into the folder
  std::string note;                  // one sentence when a figure was not drawn
};

// A gnuplot single-quoted string.
std::string gnuplot_string(const std::string& s);

// Runs `gnuplot` (a name looked up on PATH, or a path) on DIR/script, its messages to
// DIR/gnuplot.log, and checks that it wrote each of `figures` (PNG files in DIR).
PlotOutcome run_gnuplot(const std::string& dir, const std::string& script, const std::vector<std::string>& figures,
                        const std::string& gnuplot = "gnuplot");

}  // namespace candide
