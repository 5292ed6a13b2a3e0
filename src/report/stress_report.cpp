#include "report/stress_report.h"

#include <fmt/format.h>

#include <sstream>

#include "report/atomic_file.h"
#include "report/markdown.h"

namespace shearbox::report {
namespace {

std::string first_line_starting(const std::string& text, const std::string& prefix) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind(prefix, 0) == 0) return line;
  return {};
}

std::string yes_no(bool value) { return value ? "yes" : "no"; }

nlohmann::json number_json(double value) { return std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value); }

}  // namespace

StressFigures stress_figures(const StressCaseResult& result) {
  StressFigures f;
  f.finished = result.run.finished();
  f.nan = result.run.folder.series_has_nan || result.run.error_text.find("NaN") != std::string::npos;
  if (const std::optional<RunSummary>& summary = result.run.folder.summary) {
    f.max_overlap = summary->max_overlap_ratio;
    f.max_p99 = summary->max_overlap_ratio_p99.value_or(NAN);
    for (const auto& [name, stage] : summary->stages) {
      const double p99 = stage.max_overlap_ratio_p99;
      if (std::isfinite(p99)) f.max_p99 = std::isnan(f.max_p99) ? p99 : std::max(f.max_p99, p99);
    }
    f.out_of_model_range = summary->model_range.overlap_above_10_percent ||
                           summary->model_range.max_overlap_above_10_percent;
    f.mu_b_mean = summary->mu_b_mean;
    f.dilation_final = summary->dilation_final;
  }
  for (const protocol::ElementaryResult& r : result.elementary) {
    if (!r.finished) {
      ++f.elementary_failed;
      continue;
    }
    f.elementary_worst_error = std::isnan(f.elementary_worst_error) ? r.error : std::max(f.elementary_worst_error, r.error);
    if (r.name == "drop e=1") f.energy_drift = r.measured * r.measured - 1.0;
  }
  f.message = first_line_starting(result.run.error_text, "error:");
  if (f.message.empty()) f.message = first_line_starting(result.run.error_text, "warning:");
  if (f.message.empty() && result.run.timed_out) f.message = "stopped at the time limit";
  return f;
}

void write_stress_report(const std::filesystem::path& directory, const StressInputs& inputs) {
  nlohmann::json json;
  json["scene"] = inputs.scene_path;
  json["command"] = inputs.command_line;
  std::string md = "# shearbox stress: " + inputs.scene_path + "\n\nMade by:\n\n```sh\n" + inputs.command_line +
                   "\n```\n\n";
  md += "Each case changes one input of the scene (and of the elementary cases) to an edge of its range and runs "
        "`shearbox run` on each backend (folders in `runs/CASE-BACKEND`). Columns: exit code (README \"Exit codes\"); "
        "NaN in series.csv or named by the failure; the largest overlap / radius and the largest per-stage 99th "
        "percentile (summary.json); **out of range** = the summary's `model_range` flags (99th percentile of a "
        "stage, or the largest overlap, above 10 % of the radius); mu_b_mean and the final dilation; from the "
        "elementary cases the worst error against the closed forms and the energy drift of an elastic impact "
        "(e = 1: KE after / KE before - 1).\n\n" +
        inputs.time_step_note + "\n\n";
  md += table_header({"case", "backend", "change", "exit", "finished", "NaN", "max overlap", "p99", "out of range",
                      "mu_b_mean", "z* final", "wall s", "elementary worst error", "elementary failed", "energy drift",
                      "message"});
  for (const StressCaseResult& c : inputs.cases) {
    const StressFigures f = stress_figures(c);
    const std::string elementary_failed =
        c.elementary.empty() ? "-" : fmt::format("{}/{}", f.elementary_failed, c.elementary.size());
    md += table_row({c.name, c.backend, c.description, std::to_string(c.run.exit_code), yes_no(f.finished),
                     yes_no(f.nan), number_text(f.max_overlap, 3), number_text(f.max_p99, 3),
                     yes_no(f.out_of_model_range), number_text(f.mu_b_mean, 3), number_text(f.dilation_final, 3),
                     number_text(c.run.wall_time_s, 3), number_text(f.elementary_worst_error, 3), elementary_failed,
                     number_text(f.energy_drift, 3), f.message.empty() ? "" : "`" + f.message + "`"});
    nlohmann::json entry{{"name", c.name},
                         {"backend", c.backend},
                         {"description", c.description},
                         {"command", c.run.command},
                         {"exit_code", c.run.exit_code},
                         {"finished", f.finished},
                         {"nan", f.nan},
                         {"max_overlap_ratio", number_json(f.max_overlap)},
                         {"max_overlap_ratio_p99", number_json(f.max_p99)},
                         {"out_of_model_range", f.out_of_model_range},
                         {"mu_b_mean", number_json(f.mu_b_mean)},
                         {"dilation_final", number_json(f.dilation_final)},
                         {"wall_time_s", c.run.wall_time_s},
                         {"elementary_worst_error", number_json(f.elementary_worst_error)},
                         {"elementary_failed", f.elementary_failed},
                         {"energy_drift", number_json(f.energy_drift)},
                         {"message", f.message},
                         {"elementary_note", c.elementary_note}};
    for (const protocol::ElementaryResult& r : c.elementary)
      entry["elementary"].push_back({{"name", r.name},
                                     {"finished", r.finished},
                                     {"expected", r.expected},
                                     {"measured", number_json(r.measured)},
                                     {"error", number_json(r.error)},
                                     {"max_overlap_ratio", r.max_overlap_ratio},
                                     {"steps", r.steps},
                                     {"note", r.note}});
    json["cases"].push_back(entry);
  }
  md += "\nElementary cases per stress case: see `stress.json` (`cases[].elementary`).\n";
  for (const StressCaseResult& c : inputs.cases)
    if (!c.elementary_note.empty()) md += fmt::format("- {} ({}): {}\n", c.name, c.backend, c.elementary_note);
  write_file_atomically((directory / "report.md").string(), md);
  write_file_atomically((directory / "stress.json").string(), json.dump(2) + "\n");
}

}  // namespace shearbox::report
