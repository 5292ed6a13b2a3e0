// Line and point charts as PNG, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal).
// The gnuplot script (NAME.gp) and its data (NAME.dat) are written beside NAME.png, so a chart
// can be re-drawn or restyled by hand; both are deterministic (same spec, same bytes).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shearbox::report {

struct PlotCurve {
  std::string label;             // legend entry; empty = none
  std::vector<double> x, y;      // same length; non-finite values are gaps
  std::vector<double> y_error;   // half-width of the error bar per point; empty = none
  bool points = false;           // points instead of a line
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<PlotCurve> curves;
  bool log_x = false, log_y = false;  // non-positive values are skipped on a log axis
};

// Writes png_path, with the gnuplot script and data beside it; throws std::runtime_error naming
// gnuplot if it is missing or fails, std::invalid_argument for curves of unequal lengths.
void write_plot_png(const std::filesystem::path& png_path, const PlotSpec& spec);

}  // namespace shearbox::report
