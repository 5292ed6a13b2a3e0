#include "report/plot.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "report/atomic_file.h"
#include "report/subprocess.h"

namespace shearbox::report {
namespace {

// A gnuplot single-quoted string: no escapes inside, a quote is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

bool plottable(double value, bool log_axis) { return std::isfinite(value) && (!log_axis || value > 0.0); }

// A number for the data file; gnuplot reads the token NaN as a missing point.
std::string number(double value, bool ok) { return ok && std::isfinite(value) ? fmt::format("{:.10g}", value) : "NaN"; }

// One block per curve (gnuplot `index`), blocks separated by two blank lines; a point that cannot
// be drawn becomes NaN so lines break there instead of joining across it.
std::string data_text(const PlotSpec& spec) {
  std::string text;
  for (std::size_t c = 0; c < spec.curves.size(); ++c) {
    const PlotCurve& curve = spec.curves[c];
    text += fmt::format("# curve {}: {}\n", c, curve.label);
    for (std::size_t i = 0; i < curve.x.size(); ++i) {
      const bool ok = plottable(curve.x[i], spec.log_x) && plottable(curve.y[i], spec.log_y);
      text += number(curve.x[i], ok) + ' ' + number(curve.y[i], ok);
      if (!curve.y_error.empty()) text += ' ' + number(curve.y_error[i], ok);
      text += '\n';
    }
    text += "\n\n";
  }
  return text;
}

bool has_points(const PlotCurve& curve, const PlotSpec& spec) {
  for (std::size_t i = 0; i < curve.x.size(); ++i)
    if (plottable(curve.x[i], spec.log_x) && plottable(curve.y[i], spec.log_y)) return true;
  return false;
}

std::string script_text(const PlotSpec& spec, const std::string& png_name, const std::string& data_name) {
  std::string script;
  script += "set terminal pngcairo noenhanced size 800,560 font 'sans,11'\n";
  script += "set output " + quoted(png_name) + "\n";
  script += "set datafile missing 'NaN'\n";
  script += "set title " + quoted(spec.title) + "\n";
  script += "set xlabel " + quoted(spec.x_label) + "\n";
  script += "set ylabel " + quoted(spec.y_label) + "\n";
  script += "set grid\nset key outside right top box\n";
  if (spec.log_x) script += "set logscale x\n";
  if (spec.log_y) script += "set logscale y\n";
  std::vector<std::string> plots;
  for (std::size_t c = 0; c < spec.curves.size(); ++c) {
    const PlotCurve& curve = spec.curves[c];
    if (!has_points(curve, spec)) continue;  // gnuplot refuses a block without a drawable point
    const std::string title = curve.label.empty() ? "notitle" : "title " + quoted(curve.label);
    const std::string style = !curve.y_error.empty() ? (curve.points ? "yerrorbars pt 7 ps 1" : "yerrorlines")
                              : curve.points        ? "points pt 7 ps 1"
                                                    : "lines lw 2";
    const std::string columns = curve.y_error.empty() ? "1:2" : "1:2:3";
    plots.push_back(fmt::format("{} index {} using {} with {} lt {} {}", quoted(data_name), c, columns, style, c + 1,
                                title));
  }
  if (plots.empty()) {
    script += "unset logscale\nset label 1 'no data' at graph 0.5, graph 0.5 center\nplot [0:1] [0:1] NaN notitle\n";
    return script;
  }
  script += "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) script += (i ? ", \\\n     " : "") + plots[i];
  return script + "\n";
}

}  // namespace

void write_plot_png(const std::filesystem::path& png_path, const PlotSpec& spec) {
  for (const PlotCurve& curve : spec.curves) {
    if (curve.x.size() != curve.y.size())
      throw std::invalid_argument(fmt::format("plot '{}': curve '{}' has {} x and {} y values", spec.title,
                                              curve.label, curve.x.size(), curve.y.size()));
    if (!curve.y_error.empty() && curve.y_error.size() != curve.y.size())
      throw std::invalid_argument(fmt::format("plot '{}': curve '{}' has {} y values and {} error bars", spec.title,
                                              curve.label, curve.y.size(), curve.y_error.size()));
  }
  const std::filesystem::path directory = png_path.has_parent_path() ? png_path.parent_path() : ".";
  std::filesystem::path script_path = png_path, data_path = png_path;
  script_path.replace_extension(".gp");
  data_path.replace_extension(".dat");
  write_file_atomically(data_path.string(), data_text(spec));
  write_file_atomically(script_path.string(),
                        script_text(spec, png_path.filename().string(), data_path.filename().string()));
  // gnuplot runs in the PNG's folder so the script names its files relatively (relocatable).
  ProcessOptions options;
  options.working_directory = directory;
  std::filesystem::path log_path = png_path;
  log_path.replace_extension(".gnuplot.log");
  options.stderr_path = std::filesystem::absolute(log_path);
  const ProcessResult result = run_process({"gnuplot", script_path.filename().string()}, options);
  if (result.exit_code != 0 || !std::filesystem::exists(png_path))
    throw std::runtime_error(fmt::format("gnuplot failed on {} (exit {}); its messages are in {}",
                                         script_path.string(), result.exit_code, log_path.string()));
  std::filesystem::remove(log_path);
}

}  // namespace shearbox::report
