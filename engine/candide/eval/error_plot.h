#pragma once
// The paper's Figure 6 for our runs: the absolute error per frame of the three rotations
// and the eyebrow raiser, one curve per method, drawn by gnuplot (Debian's gnuplot-nox) from
// a data file and a script written beside the figures, so a figure can be redrawn or
// restyled with `gnuplot figure6.gp` alone.
#include <string>
#include <vector>

#include "candide/eval/gnuplot_run.h"
#include "candide/eval/sequence_evaluation.h"

namespace candide {

// The parameter of b the paper's Figure 6 calls the eyebrow raiser: the free unit whose
// model name holds "brow raiser" (AUV5, the outer brow raiser, in the default six), else the
// first free AU; -1 when no AU is free.
int eyebrow_raiser_parameter(const Model& model, const std::vector<std::string>& au_codes);

// Writes DIR/figure_data.tsv and DIR/figures.gp, runs `gnuplot` (a name looked up on PATH,
// or a path) on them, and checks the PNGs it made: figure6.png (rx, ry, rz, the brow raiser)
// and vertex_error.png (the mean vertex error). A missing or failing gnuplot is not an
// error: the outcome's note says so and the tables are still written.
PlotOutcome plot_error_curves(const std::string& dir, const std::vector<MethodRun>& runs, const Model& model,
                              const std::vector<std::string>& au_codes, const std::string& title,
                              const std::string& gnuplot = "gnuplot");

}  // namespace candide
