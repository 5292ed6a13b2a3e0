#include "report/compare_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "report/atomic_file.h"
#include "report/markdown.h"
#include "report/plot.h"
#include "report/welch_interval.h"

namespace shearbox::report {
namespace {

// The figures of the table: the key compare.json gives it, its label, and the summary's member.
struct Figure {
  const char* key;
  const char* label;
  double (*value)(const RunSummary&);
};
constexpr Figure kResultFigures[] = {
    {"mu_b_mean", "mu_b, window mean", [](const RunSummary& s) { return s.mu_b_mean; }},
    {"mu_b_peak", "mu_b, peak", [](const RunSummary& s) { return s.mu_b_peak; }},
    {"x_star_at_peak", "x* at the peak", [](const RunSummary& s) { return s.x_star_at_peak; }},
    {"dilation_final", "final dilation z*", [](const RunSummary& s) { return s.dilation_final; }},
    {"packing_fraction", "packing fraction after loading", [](const RunSummary& s) { return s.packing_fraction; }},
    {"coordination_number", "coordination number after loading",
     [](const RunSummary& s) { return s.coordination_number; }},
    {"plate_z_after_loading", "plate height after loading (m)",
     [](const RunSummary& s) { return s.plate_z_after_loading; }},
    {"reequilibration_plate_change", "plate change in re-equilibration (m)",
     [](const RunSummary& s) { return s.reequilibration_plate_change; }},
    {"max_overlap_ratio", "largest overlap / radius", [](const RunSummary& s) { return s.max_overlap_ratio; }},
};
constexpr Figure kCostFigures[] = {
    {"wall_time_s", "wall time (s)", [](const RunSummary& s) { return s.wall_time_s; }},
    {"steps", "steps", [](const RunSummary& s) { return static_cast<double>(s.steps); }},
    {"time_step", "time step (s)", [](const RunSummary& s) { return s.time_step; }},
    {"sphere_steps_per_s", "sphere-steps per second", [](const RunSummary& s) { return s.sphere_steps_per_s; }},
};

// A figure of a run, NaN without a summary.
double figure_of(const RunOutcome& run, double (*value)(const RunSummary&)) {
  return run.folder.summary ? value(*run.folder.summary) : NAN;
}

std::string status_text(const RunOutcome& run) {
  if (run.exit_code == 0) return "finished";
  return fmt::format("failed, exit {}{}", run.exit_code, run.timed_out ? " (time limit)" : "");
}

std::string figure_rows(const CompareInputs& inputs, const Figure* begin, const Figure* end,
                        nlohmann::json& figures) {
  std::string text;
  for (const Figure* f = begin; f != end; ++f) {
    std::vector<std::string> cells{f->label};
    const double ref = figure_of(inputs.backends.front().run, f->value);
    nlohmann::json entry;
    for (const CompareBackendRun& b : inputs.backends) {
      const double value = figure_of(b.run, f->value);
      cells.push_back(number_text(value));
      entry[b.backend] = std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value);
    }
    for (std::size_t i = 1; i < inputs.backends.size(); ++i) {
      const double value = figure_of(inputs.backends[i].run, f->value);
      const double difference = value - ref;
      const double relative = ref != 0.0 ? difference / std::abs(ref) : NAN;
      cells.push_back(number_text(difference));
      cells.push_back(percent_text(relative));
      entry["difference_" + inputs.backends[i].backend] = std::isnan(difference) ? nlohmann::json(nullptr)
                                                                                 : nlohmann::json(difference);
    }
    figures[f->key] = entry;
    text += table_row(cells);
  }
  return text;
}

void write_charts(const std::filesystem::path& directory, const CompareInputs& inputs) {
  PlotSpec mu{"mu_b = F_S / F_N against x* (shear stage)", "x* = shear displacement / D", "mu_b", {}, false, false};
  PlotSpec z{"z* (dilation) against x* (shear stage)", "x* = shear displacement / D", "z* = plate rise / D", {}, false,
             false};
  for (const CompareBackendRun& b : inputs.backends) {
    mu.curves.push_back({b.backend, b.run.folder.shear.x_star, b.run.folder.shear.mu_b, {}, false});
    z.curves.push_back({b.backend, b.run.folder.shear.x_star, b.run.folder.shear.z_star, {}, false});
  }
  write_plot_png(directory / "mu_b.png", mu);
  write_plot_png(directory / "z_star.png", z);
}

std::string elementary_section(const CompareInputs& inputs, nlohmann::json& out) {
  const std::vector<protocol::ElementaryResult>* first = nullptr;
  for (const CompareBackendRun& b : inputs.backends)
    if (!b.elementary.empty()) first = first ? first : &b.elementary;
  if (!first) return "Elementary cases: skipped.\n";
  std::string text =
      "Each case is a small world run through the engine interface with the scene's numerics "
      "(src/protocol/elementary_cases.h states the closed forms). Error = |measured - closed form| / reference "
      "(the closed form unless noted).\n\n";
  std::vector<std::string> header{"case", "quantity", "closed form"};
  for (const CompareBackendRun& b : inputs.backends) {
    header.push_back(b.backend + " measured");
    header.push_back(b.backend + " error");
    header.push_back(b.backend + " steps");
  }
  text += table_header(header);
  for (std::size_t i = 0; i < first->size(); ++i) {
    std::vector<std::string> cells{(*first)[i].name, (*first)[i].quantity, number_text((*first)[i].expected, 6)};
    std::string notes;
    for (const CompareBackendRun& b : inputs.backends) {
      if (i >= b.elementary.size()) {
        cells.insert(cells.end(), {"-", "-", "-"});
        continue;
      }
      const protocol::ElementaryResult& r = b.elementary[i];
      cells.push_back(r.finished ? number_text(r.measured, 6) : "failed");
      cells.push_back(r.finished ? number_text(r.error, 3) : "-");
      cells.push_back(std::to_string(r.steps));
      if (!r.note.empty()) notes += (notes.empty() ? "" : "; ") + b.backend + ": " + r.note;
      out[b.backend].push_back({{"name", r.name},
                                {"quantity", r.quantity},
                                {"expected", r.expected},
                                {"measured", r.finished ? nlohmann::json(r.measured) : nlohmann::json(nullptr)},
                                {"error", r.finished ? nlohmann::json(r.error) : nlohmann::json(nullptr)},
                                {"finished", r.finished},
                                {"steps", r.steps},
                                {"wall_time_s", r.wall_time_s},
                                {"max_overlap_ratio", r.max_overlap_ratio},
                                {"note", r.note}});
    }
    if (!notes.empty()) cells[0] += " (" + notes + ")";
    text += table_row(cells);
  }
  return text;
}

// --seeds: each figure's mean and spread over the seeds per engine, and each engine's difference
// from the reference with Welch's 95 % interval (unequal variances): an interval that holds 0
// means the engines agree within the packing spread.
std::string seed_section(const CompareInputs& inputs, nlohmann::json& out) {
  const CompareBackendRun& reference = inputs.backends.front();
  std::string text = fmt::format(
      "Every engine poured its own packing (`--set /protocol/packing=pour`) on seeds 1 to {} and sheared it; a "
      "figure is the mean +- the sample standard deviation over the seeds that finished (n). The difference from "
      "{} is mean(engine) - mean({}) with its 95 % confidence interval by Welch's t-test (unequal variances, "
      "Welch-Satterthwaite degrees of freedom nu); **differ** marks an interval that excludes 0.\n\n",
      inputs.seeds, reference.backend, reference.backend);
  std::vector<std::string> header{"figure"};
  for (const CompareBackendRun& b : inputs.backends) header.push_back(b.backend + " (n)");
  for (std::size_t i = 1; i < inputs.backends.size(); ++i)
    header.push_back(inputs.backends[i].backend + " - " + reference.backend + " [95 % CI] (nu)");
  text += table_header(header);
  const auto sample = [](const CompareBackendRun& b, double (*value)(const RunSummary&)) {
    std::vector<double> values;
    for (const RunOutcome& run : b.seed_runs)
      if (run.exit_code == 0)
        if (const double v = figure_of(run, value); !std::isnan(v)) values.push_back(v);
    return summarize(values);
  };
  std::vector<Figure> figures(std::begin(kResultFigures), std::end(kResultFigures));
  figures.push_back({"checks/plate_force_error", "plate force against P + W_P", [](const RunSummary& s) {
                       return s.checks ? s.checks->plate_force_error : kNotMeasured;
                     }});
  figures.push_back(kCostFigures[0]);
  for (const Figure& f : figures) {
    std::vector<std::string> cells{f.label};
    const SampleSummary ref = sample(reference, f.value);
    nlohmann::json entry;
    for (const CompareBackendRun& b : inputs.backends) {
      const SampleSummary s = sample(b, f.value);
      cells.push_back(s.count ? fmt::format("{} +- {} ({})", number_text(s.mean, 3), number_text(s.standard_deviation, 2),
                                            s.count)
                              : "-");
      entry[b.backend] = {{"n", s.count}, {"mean", s.mean}, {"sd", s.standard_deviation}};
    }
    for (std::size_t i = 1; i < inputs.backends.size(); ++i) {
      const WelchDifference d = welch_difference(ref, sample(inputs.backends[i], f.value));
      const bool differ = d.defined && std::abs(d.difference) > d.half_width;
      cells.push_back(d.defined ? fmt::format("{} [{}, {}] ({:.1f}){}", number_text(d.difference, 3),
                                              number_text(d.difference - d.half_width, 3),
                                              number_text(d.difference + d.half_width, 3), d.degrees_of_freedom,
                                              differ ? " **differ**" : "")
                                : "-");
      entry["difference_" + inputs.backends[i].backend] = {
          {"difference", d.difference}, {"half_width_95", d.defined ? nlohmann::json(d.half_width) : nlohmann::json(nullptr)},
          {"degrees_of_freedom", d.degrees_of_freedom}, {"differ", differ}};
    }
    out[f.key] = entry;
    text += table_row(cells);
  }
  text += "\nAbsent figures (-) are those an engine does not measure (docs/liggghts.md) or runs that failed.\n";
  return text;
}

}  // namespace

CurveDifference curve_difference(const ShearCurve& reference, const ShearCurve& other) {
  CurveDifference d;
  double mu_sum = 0.0, z_sum = 0.0;
  for (std::size_t i = 0; i < reference.x_star.size(); ++i) {
    const double x = reference.x_star[i];
    const double mu = interpolate(other.x_star, other.mu_b, x);
    const double z = interpolate(other.x_star, other.z_star, x);
    if (std::isnan(mu) || std::isnan(z)) continue;
    mu_sum += (mu - reference.mu_b[i]) * (mu - reference.mu_b[i]);
    z_sum += (z - reference.z_star[i]) * (z - reference.z_star[i]);
    ++d.points;
  }
  const double n = static_cast<double>(d.points);
  d.mu_b_rms = d.points ? std::sqrt(mu_sum / n) : NAN;
  d.z_star_rms = d.points ? std::sqrt(z_sum / n) : NAN;
  return d;
}

void write_compare_report(const std::filesystem::path& directory, const CompareInputs& inputs) {
  if (inputs.backends.empty()) throw std::invalid_argument("compare report: no backend");
  nlohmann::json json;
  json["scene"] = inputs.scene_path;
  json["command"] = inputs.command_line;
  json["packing"] = inputs.shared_packing ? "shared" : "own";
  const CompareBackendRun& reference = inputs.backends.front();

  std::string md = "# shearbox compare: " + inputs.scene_path + "\n\n";
  md += "Made by:\n\n```sh\n" + inputs.command_line + "\n```\n\n";
  if (inputs.shared_packing) {
    md += "**Packing: shared.** One DEM run grew and loaded the packing (`packing.json`); every engine sheared that "
          "same packing (`run --from-state`): the DEM continues bit for bit, another engine first settles it under "
          "the full load (its plate change is in the table). Differences come from the engines in shear.\n\n";
  } else if (inputs.seeds > 0) {
    md += "**Packing: own pours.** Each engine poured, loaded and sheared its own packing on every seed (below).\n\n";
  } else {
    md += "**Packing: own.** Each engine grew and loaded its own packing from the scene and sheared it: differences "
          "include the packing each engine makes.\n\n";
  }
  if (inputs.packing_run) {
    md += fmt::format("Packing run: {} in {:.1f} s (`{}`).\n\n", status_text(*inputs.packing_run),
                      inputs.packing_run->wall_time_s, inputs.packing_run->command);
    json["packing_run"] = {{"exit_code", inputs.packing_run->exit_code},
                           {"wall_time_s", inputs.packing_run->wall_time_s}};
  }
  md += "## Runs\n\n" + table_header({"backend", "status", "folder", "command"});
  for (const CompareBackendRun& b : inputs.backends) {
    md += table_row({b.backend, status_text(b.run), "`runs/" + b.run.folder.directory.filename().string() + "`",
                     "`" + b.run.command + "`"});
    json["runs"][b.backend] = {{"exit_code", b.run.exit_code}, {"wall_time_s", b.run.wall_time_s}};
  }

  if (inputs.seeds > 0) {
    md += "\n## Seeds: each engine's own pours\n\n" + seed_section(inputs, json["seeds"]);
    md += "\nThe tables below are those of seed 1.\n";
  }
  std::vector<std::string> header{"figure"};
  for (const CompareBackendRun& b : inputs.backends) header.push_back(b.backend);
  for (std::size_t i = 1; i < inputs.backends.size(); ++i) {
    header.push_back(inputs.backends[i].backend + " - " + reference.backend);
    header.push_back("relative");
  }
  md += "\n## Results (summary.json of each run)\n\n" + table_header(header);
  md += figure_rows(inputs, std::begin(kResultFigures), std::end(kResultFigures), json["figures"]);
  md += "\n## Cost\n\n" + table_header(header);
  md += figure_rows(inputs, std::begin(kCostFigures), std::end(kCostFigures), json["figures"]);
  const auto wall_time = [](const RunSummary& s) { return s.wall_time_s; };
  const auto rate = [](const RunSummary& s) { return s.sphere_steps_per_s; };
  const double reference_time = figure_of(reference.run, wall_time);
  const double reference_rate = figure_of(reference.run, rate);
  md += "\n";
  for (std::size_t i = 1; i < inputs.backends.size(); ++i) {
    const CompareBackendRun& b = inputs.backends[i];
    const double time_ratio = reference_time / figure_of(b.run, wall_time);
    const double rate_ratio = figure_of(b.run, rate) / reference_rate;
    const CurveDifference d = curve_difference(reference.run.folder.shear, b.run.folder.shear);
    md += fmt::format(
        "- {} against {}: speed ratio (wall time of {} / wall time of {}) {}; sphere-steps per second ratio {}; RMS "
        "difference of the curves over {} records of {} in the common x* range: mu_b {}, z* {}.\n",
        b.backend, reference.backend, reference.backend, b.backend, number_text(time_ratio, 3),
        number_text(rate_ratio, 3), d.points, reference.backend, number_text(d.mu_b_rms, 3),
        number_text(d.z_star_rms, 3));
    json["curves"][b.backend] = {{"mu_b_rms", d.mu_b_rms}, {"z_star_rms", d.z_star_rms}, {"points", d.points},
                                 {"speed_ratio", time_ratio}, {"sphere_steps_per_s_ratio", rate_ratio}};
  }
  md += "\nWall time and steps are those of the run in the table (from a shared packing: the shear stage, plus the "
        "re-equilibration of an engine that did not make the packing).\n";

  md += "\n## Curves\n\n![mu_b against x*](mu_b.png)\n\n![z* against x*](z_star.png)\n\n";
  write_charts(directory, inputs);
  md += "## The packing\n\n";
  if (!inputs.snapshot_png.empty()) md += "![the packed box](" + inputs.snapshot_png + ")\n\n";
  md += inputs.snapshot_note + "\n\n";
  md += "## Elementary cases\n\n" + elementary_section(inputs, json["elementary"]);
  write_file_atomically((directory / "report.md").string(), md);
  write_file_atomically((directory / "compare.json").string(), json.dump(2) + "\n");
}

}  // namespace shearbox::report
