#include "study/sweep_report.h"

#include <algorithm>
#include <fmt/format.h>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "report/atomic_file.h"
#include "report/plot.h"
#include "study/run_folder.h"

namespace shearbox::study {

using report::PlotCurve;
using report::PlotSpec;
using report::ShearCurve;

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kCurveSamples = 60;

std::string point_label(const StudySpec& study, std::size_t point) { return study.points[point].label(); }

// The label of the summary plot's curve that holds `point`: its values on the summary_curves axes.
std::string curve_label(const StudySpec& study, std::size_t point) {
  StudyPoint shown;
  for (const auto& axis : study.summary_curves)
    if (const scene::Json* value = study.points[point].find(axis)) shown.values.emplace_back(axis, *value);
  return shown.values.empty() ? std::string() : shown.label();
}

// The point's value on the summary axis as a number (its index when the value is not one).
double axis_value(const StudySpec& study, std::size_t point) {
  const scene::Json* value = study.points[point].find(study.summary_axis);
  return value && value->is_number() ? value->get<double>() : static_cast<double>(point);
}

struct Figure {
  std::string file, caption;
};

// Draws the figures; returns those written, and in `problem` why the others were not.
std::vector<Figure> write_figures(const fs::path& directory, const StudySpec& study,
                                  const std::vector<StudyMember>& members, const std::vector<MemberOutcome>& outcomes,
                                  const std::vector<PointAggregate>& aggregates, std::string& problem) {
  std::vector<Figure> figures;
  try {
    PlotSpec mu_b{"bulk friction, mean over packings", "x* = x / D", "mu_b = F_S / F_N", {}};
    PlotSpec z_star{"dilation, mean over packings", "x* = x / D", "z* = z / D", {}};
    for (std::size_t p = 0; p < study.points.size(); ++p) {
      std::vector<ShearCurve> curves;
      for (std::size_t m = 0; m < members.size(); ++m)
        if (members[m].point == p && outcomes[m].figures)
          curves.push_back(read_shear_curve(directory / "members" / members[m].name));
      const MeanCurve mean = mean_shear_curve(curves, kCurveSamples);
      if (mean.x_star.empty()) continue;
      const std::string label = point_label(study, p) + fmt::format(" (n={})", curves.size());
      mu_b.curves.push_back({label, mean.x_star, mean.mu_b, {}, false});
      z_star.curves.push_back({label, mean.x_star, mean.z_star, {}, false});
    }
    if (!mu_b.curves.empty()) {
      write_plot_png(directory / "mu_b_x_star.png", mu_b);
      write_plot_png(directory / "z_star_x_star.png", z_star);
      figures.push_back({"mu_b_x_star.png", "mu_b against x*, each point the mean of its packings"});
      figures.push_back({"z_star_x_star.png", "z* against x*, each point the mean of its packings"});
    }
    // Every member's mu_b against its packing fraction after loading: how much the density decides.
    PlotSpec density{"bulk friction against packing density, one mark per member", "packing fraction after loading",
                     "mu_b", {}};
    for (std::size_t p = 0; p < study.points.size(); ++p) {
      PlotCurve window{point_label(study, p) + " window", {}, {}, {}, true};
      PlotCurve peak{point_label(study, p) + " peak", {}, {}, {}, true};
      for (std::size_t m = 0; m < members.size(); ++m)
        if (members[m].point == p && outcomes[m].figures) {
          window.x.push_back(outcomes[m].figures->packing_fraction);
          window.y.push_back(outcomes[m].figures->mu_b_mean);
          peak.x.push_back(outcomes[m].figures->packing_fraction);
          peak.y.push_back(outcomes[m].figures->mu_b_peak);
        }
      if (window.x.empty()) continue;
      density.curves.push_back(std::move(window));
      density.curves.push_back(std::move(peak));
    }
    if (!density.curves.empty()) {
      write_plot_png(directory / "members_mu_b_packing_fraction.png", density);
      figures.push_back({"members_mu_b_packing_fraction.png",
                         "mu_b (window mean and peak) of every member against its packing fraction after loading"});
    }
    if (study.summary_axis.empty()) return figures;

    // One curve per combination of the other axes, against the summary axis, with +- one
    // standard deviation over the packings.
    const std::string axis_name = StudyPoint{{{study.summary_axis, scene::Json("")}}}.label();
    const std::string x_label = axis_name.substr(0, axis_name.size() - 1);
    struct Summary {
      std::size_t figure;
      const char* file;
      const char* title;
    };
    const std::array<Summary, 6> summaries{
        {{0, "summary_mu_b_mean.png", "mu_b over the averaging window"},
         {1, "summary_mu_b_peak.png", "peak mu_b"},
         {3, "summary_dilation_final.png", "z* at the end of shear"},
         {5, "summary_max_overlap_ratio.png", "largest overlap / smaller radius"},
         {8, "summary_mean_chain_bodies.png", "force chains at the end of shear: mean bodies per chain"},
         {9, "summary_longest_chain_span.png", "force chains at the end of shear: longest chain's span / D"}}};
    for (const Summary& summary : summaries) {
      PlotSpec spec{summary.title, x_label, kFigureNames[summary.figure], {}, study.summary_log_x, false};
      std::map<std::string, std::size_t> curve_of_group;
      for (std::size_t p = 0; p < study.points.size(); ++p) {
        if (aggregates[p].finished == 0) continue;
        const std::string group = curve_label(study, p);
        auto [entry, inserted] = curve_of_group.try_emplace(group, spec.curves.size());
        if (inserted) spec.curves.push_back({group, {}, {}, {}, true});
        PlotCurve& curve = spec.curves[entry->second];
        curve.x.push_back(axis_value(study, p));
        curve.y.push_back(aggregates[p].mean[summary.figure]);
        curve.y_error.push_back(aggregates[p].deviation[summary.figure]);
      }
      if (spec.curves.empty()) continue;
      write_plot_png(directory / summary.file, spec);
      figures.push_back({summary.file, std::string(summary.title) + " against " + x_label +
                                           " (mean, error bar one standard deviation over packings)"});
    }
  } catch (const std::exception& error) {
    problem = error.what();
  }
  return figures;
}

std::string mean_and_deviation(const PointAggregate& point, std::size_t figure) {
  return fmt::format("{:.4g} ± {:.2g}", point.mean[figure], point.deviation[figure]);
}

// The envelope tau = c + sigma tan(phi) over the finished members for three readings of the
// shear stress (window, peak, residual: summary.json "lab"), a table and a plot of the points
// and the fitted lines.
std::string mohr_coulomb_section(const fs::path& directory, const std::vector<MemberOutcome>& outcomes) {
  struct Reading {
    const char* name;
    std::vector<double> sigma, tau;
  };
  std::array<Reading, 3> readings{Reading{"window", {}, {}}, Reading{"peak", {}, {}}, Reading{"residual", {}, {}}};
  for (const auto& outcome : outcomes)
    if (outcome.figures) {
      const MemberFigures& f = *outcome.figures;
      readings[0].sigma.push_back(f.normal_stress);
      readings[0].tau.push_back(f.mu_b_mean * f.normal_stress);
      readings[1].sigma.push_back(f.sigma_peak);
      readings[1].tau.push_back(f.tau_peak);
      readings[2].sigma.push_back(f.sigma_residual);
      readings[2].tau.push_back(f.tau_residual);
    }
  std::string text =
      "\n## Mohr-Coulomb envelope\n\n"
      "Least squares tau = c + sigma tan(phi) over the finished members. window: sigma the mean F_N over the "
      "averaging window / box area, tau = mu_b_mean sigma; peak: tau_peak and the sigma of its record; residual: "
      "tau and sigma averaged over the last residual_fraction of the shear (summary.json `lab`).\n\n";
  text += "| shear stress | friction angle phi (deg) | cohesion c (kPa) | R^2 | members |\n| --- | --- | --- | --- | --- |\n";
  PlotSpec plot{"Mohr-Coulomb envelope", "sigma (kPa)", "tau (kPa)", {}, false, false};
  for (const Reading& reading : readings) {
    const auto fit = fit_mohr_coulomb(reading.sigma, reading.tau);
    if (!fit) {
      text += fmt::format("| {} | not fitted: fewer than two distinct normal stresses | | | |\n", reading.name);
      continue;
    }
    text += fmt::format("| {} | {:.2f} | {:.4g} | {:.4f} | {} |\n", reading.name, fit->friction_angle_deg,
                        fit->cohesion / 1e3, fit->r_squared, fit->samples);
    PlotCurve points{std::string(reading.name), {}, {}, {}, true};
    PlotCurve line{fmt::format("{}: c = {:.3g} kPa, phi = {:.1f} deg", reading.name, fit->cohesion / 1e3,
                               fit->friction_angle_deg),
                     {}, {}, {}, false};
    for (std::size_t i = 0; i < reading.sigma.size(); ++i) {
      points.x.push_back(reading.sigma[i] / 1e3);
      points.y.push_back(reading.tau[i] / 1e3);
    }
    const double top = *std::max_element(reading.sigma.begin(), reading.sigma.end());
    const double slope = std::tan(fit->friction_angle_deg * std::numbers::pi / 180.0);
    for (const double sigma : {0.0, top}) {
      line.x.push_back(sigma / 1e3);
      line.y.push_back((fit->cohesion + sigma * slope) / 1e3);
    }
    plot.curves.push_back(points);
    plot.curves.push_back(line);
  }
  if (plot.curves.empty()) return text;
  try {
    write_plot_png(directory / "mohr_coulomb.png", plot);
    text += "\n![Mohr-Coulomb envelopes: the members' points and the fitted lines](mohr_coulomb.png)\n";
  } catch (const std::exception& error) {
    text += fmt::format("\nEnvelope not drawn: {}\n", error.what());
  }
  return text;
}

}  // namespace

MeanCurve mean_shear_curve(const std::vector<ShearCurve>& curves, std::size_t samples) {
  MeanCurve mean;
  double end = std::numeric_limits<double>::infinity();
  for (const auto& curve : curves) end = std::min(end, curve.x_star.empty() ? 0.0 : curve.x_star.back());
  if (curves.empty() || !(end > 0.0) || samples < 2) return mean;
  for (std::size_t i = 0; i < samples; ++i) {
    const double x = end * static_cast<double>(i) / static_cast<double>(samples - 1);
    double mu_b = 0.0, z_star = 0.0;
    for (const auto& curve : curves) {
      // Before a curve's first record its first value (the records start past x* = 0).
      const double at = std::clamp(x, curve.x_star.front(), curve.x_star.back());
      mu_b += report::interpolate(curve.x_star, curve.mu_b, at);
      z_star += report::interpolate(curve.x_star, curve.z_star, at);
    }
    mean.x_star.push_back(x);
    mean.mu_b.push_back(mu_b / static_cast<double>(curves.size()));
    mean.z_star.push_back(z_star / static_cast<double>(curves.size()));
  }
  return mean;
}

void write_sweep_report(const fs::path& directory, const std::string& command, const StudySpec& study,
                        const std::vector<StudyMember>& members, const std::vector<MemberOutcome>& outcomes) {
  const std::vector<PointAggregate> aggregates = aggregate_points(study, members, outcomes);
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const auto& outcome : outcomes) ++counts[static_cast<int>(outcome.status)];

  std::string text = fmt::format("# Sweep of {}\n\nBase scene `{}`, {} points x {} packings (seeds {}-{}), backend {}.\n",
                                 study.study_path.filename().string(), study.scene_path.string(), study.points.size(),
                                 study.packings, study.first_seed,
                                 study.first_seed + static_cast<std::uint64_t>(study.packings) - 1, study.backend);
  text += fmt::format("Members: {} finished, {} failed, {} interrupted, {} not run. Regenerate (finished members "
                      "are kept):\n\n    {}\n\n",
                      counts[0], counts[1], counts[2], counts[3], command);
  if (!study.common.empty()) {
    text += "Every member sets";
    for (const auto& [pointer, value] : study.common) text += fmt::format(" `{}={}`", pointer, value.dump());
    text += ".\n\n";
  }
  text += "## Per point (mean ± standard deviation over the finished packings)\n\n"
          "| point | n | mu_b_mean | mu_b_peak | x*_at_peak | z*_final | packing fraction | max overlap ratio | "
          "strong fraction | tail decay rate | mean chain (bodies) | longest chain (D) | tau_peak (Pa) | "
          "sigma_peak (Pa) | phi_peak (deg) | x at peak (m) | tau_residual (Pa) | sigma_residual (Pa) | "
          "phi_residual (deg) | psi_max (deg) | fabric anisotropy | coordination per clump | sigma_n (kPa) |\n"
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- "
          "| --- | --- | --- | --- | --- |\n";
  for (std::size_t p = 0; p < study.points.size(); ++p) {
    const PointAggregate& point = aggregates[p];
    text += fmt::format("| {} | {}{} |", point_label(study, p), point.finished,
                        point.failed ? fmt::format(" ({} failed)", point.failed) : std::string());
    for (std::size_t f = 0; f < kFigureCount; ++f)
      text += fmt::format(" {} |", point.finished ? mean_and_deviation(point, f) : std::string("-"));
    text += fmt::format(" {:.4g} |\n", point.normal_stress / 1e3);
  }
  if (study.mohr_coulomb) text += mohr_coulomb_section(directory, outcomes);

  std::string failures;
  for (std::size_t m = 0; m < members.size(); ++m)
    if (outcomes[m].status == MemberStatus::failed || outcomes[m].status == MemberStatus::interrupted)
      failures += fmt::format("- `{}` ({}): {}, exit code {}, log `logs/{}.log`\n", members[m].name,
                              point_label(study, members[m].point), status_name(outcomes[m].status),
                              outcomes[m].exit_code, members[m].name);
  if (!failures.empty()) text += "\n## Members that did not finish\n\n" + failures;

  std::string problem;
  const std::vector<Figure> figures = write_figures(directory, study, members, outcomes, aggregates, problem);
  text += "\n## Figures\n\n";
  for (const Figure& figure : figures) text += fmt::format("![{}]({})\n\n", figure.caption, figure.file);
  if (!problem.empty()) text += "Figures not drawn: " + problem + "\n";
  text += "\nPer member: `table.csv`; each member's run in `members/NAME/`, its output in `logs/NAME.log`.\n";
  report::write_file_atomically((directory / "report.md").string(), text);
}

}  // namespace shearbox::study
