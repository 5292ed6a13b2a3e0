#include "report/tradeoff_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "report/atomic_file.h"
#include "report/markdown.h"
#include "report/plot.h"

namespace shearbox::report {

void write_tradeoff_report(const std::filesystem::path& directory, const TradeoffInputs& inputs) {
  const std::vector<SettingAssessment>& assessments = inputs.assessments;
  const SettingAssessment& ref = assessments.at(inputs.reference);
  nlohmann::json json;
  json["scene"] = inputs.scene_path;
  json["command"] = inputs.command_line;
  json["seeds"] = inputs.seeds;
  json["reference"] = ref.name;

  std::string md = "# shearbox tradeoff: " + inputs.scene_path + "\n\nMade by:\n\n```sh\n" + inputs.command_line +
                   "\n```\n\n";
  md += fmt::format(
      "Every setting ran on the same {} packings (scene seeds {}). **Reference: `{}`** ({}), the finest DEM run. "
      "Error = |mean over the seeds - the reference's mean over its seeds|. **Noise floor** = the sample standard "
      "deviation of the reference over its seeds (the spread between packings). A setting is within tolerance when "
      "all its runs finished and each error is at most max(noise floor, {:g} % of the reference). Wall time: mean "
      "over the seeds, whole run (growth, loading, shear) as summary.json's wall_time_s.\n\n",
      inputs.seeds.size(), fmt::join(inputs.seeds, ", "), ref.name, inputs.settings[inputs.reference].setting.description,
      100.0 * kTradeoffRelativeTolerance);
  md += inputs.float32_note + "\n\n## Noise floor (reference)\n\n" + table_header({"figure", "mean", "noise floor", "relative", "tolerance"});
  for (std::size_t m = 0; m < std::size(kTradeoffMetrics); ++m) {
    const MetricError& e = ref.metrics[m];
    md += table_row({kTradeoffMetrics[m], number_text(e.mean), number_text(e.spread, 3),
                     percent_text(e.spread / std::abs(e.mean)), number_text(e.tolerance, 3)});
    json["noise_floor"][kTradeoffMetrics[m]] = {{"mean", e.mean}, {"spread", e.spread}, {"tolerance", e.tolerance}};
  }

  md += "\n## Settings\n\n";
  std::vector<std::string> header{"setting", "changes", "finished", "wall time (s)"};
  for (const char* metric : kTradeoffMetrics) {
    header.push_back(std::string(metric) + " (spread)");
    header.push_back("error");
  }
  header.push_back("worst error / tolerance");
  header.push_back("within");
  md += table_header(header);
  for (std::size_t i = 0; i < assessments.size(); ++i) {
    const SettingAssessment& a = assessments[i];
    std::vector<std::string> cells{"`" + a.name + "`", inputs.settings[i].setting.description,
                                   fmt::format("{}/{}", a.finished, a.runs), number_text(a.wall_time_s, 3)};
    nlohmann::json entry{{"backend", a.backend},   {"description", inputs.settings[i].setting.description},
                         {"finished", a.finished}, {"runs", a.runs},
                         {"wall_time_s", a.wall_time_s}, {"within_tolerance", a.within_tolerance},
                         {"overrides", inputs.settings[i].setting.overrides}, {"float32", inputs.settings[i].setting.float32}};
    for (std::size_t m = 0; m < a.metrics.size(); ++m) {
      const MetricError& e = a.metrics[m];
      cells.push_back(number_text(e.mean) + " (" + number_text(e.spread, 2) + ")");
      cells.push_back(number_text(e.error, 3));
      entry[kTradeoffMetrics[m]] = {{"mean", e.mean}, {"spread", e.spread}, {"error", e.error}};
    }
    for (const RunOutcome& run : inputs.settings[i].runs) entry["exit_codes"].push_back(run.exit_code);
    cells.push_back(number_text(a.worst_normalised_error, 3));
    cells.push_back(a.within_tolerance ? "yes" : "no");
    md += table_row(cells);
    json["settings"][a.name] = entry;
  }

  // Pareto charts: error against wall time, one curve per backend.
  PlotSpec mu{"error of mu_b_mean against wall time", "wall time per run (s)", "|mu_b_mean - reference|", {}, true,
              false};
  PlotSpec worst{"worst error / tolerance against wall time (1 = at tolerance)", "wall time per run (s)",
                 "max over mu_b_mean, mu_b_peak, dilation_final of error / tolerance", {}, true, false};
  for (const std::string backend : {"dem", "bullet"}) {
    PlotCurve mu_curve{backend, {}, {}, {}, true}, worst_curve{backend, {}, {}, {}, true};
    for (const SettingAssessment& a : assessments) {
      if (a.backend != backend) continue;
      mu_curve.x.push_back(a.wall_time_s);
      mu_curve.y.push_back(a.metrics[0].error);
      mu_curve.y_error.push_back(std::isnan(a.metrics[0].spread) ? 0.0 : a.metrics[0].spread);
      worst_curve.x.push_back(a.wall_time_s);
      worst_curve.y.push_back(a.worst_normalised_error);
    }
    if (!mu_curve.x.empty()) {
      mu.curves.push_back(mu_curve);
      worst.curves.push_back(worst_curve);
    }
  }
  PlotCurve floor{"noise floor", {}, {}, {}, false};
  for (const SettingAssessment& a : assessments)
    if (std::isfinite(a.wall_time_s)) floor.x.push_back(a.wall_time_s);
  std::sort(floor.x.begin(), floor.x.end());
  if (!floor.x.empty()) floor.x = {floor.x.front(), floor.x.back()};
  floor.y.assign(floor.x.size(), ref.metrics[0].tolerance);
  mu.curves.push_back(floor);
  write_plot_png(directory / "pareto_mu_b_mean.png", mu);
  write_plot_png(directory / "pareto_worst.png", worst);
  md += "\n![error of mu_b_mean against wall time (bars: spread over the seeds)](pareto_mu_b_mean.png)\n\n"
        "![worst normalised error against wall time](pareto_worst.png)\n\n## Recommendation\n\n";

  const auto setting_of = [&](const SettingAssessment& a) -> const TradeoffSetting& {
    return std::find_if(inputs.settings.begin(), inputs.settings.end(),
                        [&](const TradeoffSettingRuns& s) { return s.setting.name == a.name; })
        ->setting;
  };
  // The scene defaults can follow only a scene value: single precision is another executable,
  // so it is reported beside the recommendation, not as one.
  for (const std::string backend : {"dem", "bullet"}) {
    const SettingAssessment* cheapest = nullptr;
    bool any = false;
    for (const SettingAssessment& a : assessments) {
      if (a.backend != backend || setting_of(a).float32) continue;
      any = true;
      if (a.within_tolerance && (!cheapest || a.wall_time_s < cheapest->wall_time_s)) cheapest = &a;
    }
    if (!any) continue;
    if (cheapest) {
      md += fmt::format("- **{}**: `{}` ({}), {} s per run, worst error / tolerance {}.\n", backend, cheapest->name,
                        setting_of(*cheapest).description, number_text(cheapest->wall_time_s, 3),
                        number_text(cheapest->worst_normalised_error, 3));
      json["recommended"][backend] = cheapest->name;
    } else {
      md += fmt::format("- **{}**: no setting is within tolerance of the reference.\n", backend);
      json["recommended"][backend] = nullptr;
    }
  }
  for (const SettingAssessment& a : assessments)
    if (setting_of(a).float32)
      md += fmt::format("- Single precision (`{}`, the scene's numerics in `shearbox-float32`): {}, {} s per run, "
                        "worst error / tolerance {}.\n",
                        a.name, a.within_tolerance ? "within tolerance" : "not within tolerance",
                        number_text(a.wall_time_s, 3), number_text(a.worst_normalised_error, 3));
  write_file_atomically((directory / "report.md").string(), md);
  write_file_atomically((directory / "tradeoff.json").string(), json.dump(2) + "\n");
}

}  // namespace shearbox::report
