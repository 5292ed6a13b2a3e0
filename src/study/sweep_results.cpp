#include "study/sweep_results.h"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "report/atomic_file.h"
#include "study/csv_table.h"
#include "study/run_directory.h"
#include "study/run_folder.h"

namespace shearbox::study {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json_file(const fs::path& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path.string());
  return nlohmann::json::parse(file);
}

// A CSV cell: quoted when it holds a comma or a quote.
std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::array<double, kFigureCount> figure_values(const MemberFigures& f) {
  return {f.mu_b_mean,       f.mu_b_peak,       f.x_star_at_peak,    f.dilation_final,   f.packing_fraction,
          f.max_overlap_ratio, f.strong_fraction, f.tail_decay_rate, f.mean_chain_bodies, f.longest_chain_span,
          f.tau_peak, f.sigma_peak, f.phi_peak_deg, f.shear_displacement_at_peak, f.tau_residual, f.sigma_residual,
          f.phi_residual_deg, f.psi_max_deg, f.fabric_anisotropy, f.coordination_per_clump};
}

const char* status_name(MemberStatus status) {
  switch (status) {
    case MemberStatus::finished: return "finished";
    case MemberStatus::failed: return "failed";
    case MemberStatus::interrupted: return "interrupted";
    case MemberStatus::not_run: return "not_run";
  }
  return "not_run";
}

MemberFigures read_member_figures(const fs::path& member_directory, const std::array<double, 2>& window,
                                  double area) {
  const std::optional<report::RunSummary> read = read_summary(member_directory);
  if (!read) throw std::runtime_error("cannot read " + (member_directory / kSummaryFile).string());
  const report::RunSummary& summary = *read;
  MemberFigures figures;
  figures.mu_b_mean = summary.mu_b_mean;
  figures.mu_b_peak = summary.mu_b_peak;
  figures.x_star_at_peak = summary.x_star_at_peak;
  figures.dilation_final = summary.dilation_final;
  figures.packing_fraction = summary.packing_fraction;
  figures.max_overlap_ratio = summary.max_overlap_ratio;
  // The figures of blocks a summary may lack (force chains of an interrupted run, the final
  // fabric likewise; every block the lab figures added, in a summary written before them): NaN then.
  const report::ForceChainsSummary chains = summary.force_chains.value_or(report::ForceChainsSummary{});
  figures.strong_fraction = chains.strong_fraction;
  figures.tail_decay_rate = chains.tail_decay_rate;
  figures.mean_chain_bodies = chains.mean_chain_bodies;
  figures.longest_chain_span = chains.longest_chain_span;
  const report::LabSummary lab = summary.lab.value_or(report::LabSummary{});
  figures.tau_peak = lab.tau_peak;
  figures.sigma_peak = lab.sigma_peak;
  figures.phi_peak_deg = lab.phi_peak_deg;
  figures.shear_displacement_at_peak = lab.shear_displacement_at_peak;
  figures.tau_residual = lab.tau_residual;
  figures.sigma_residual = lab.sigma_residual;
  figures.phi_residual_deg = lab.phi_residual_deg;
  figures.psi_max_deg = lab.psi_max_deg;
  const report::FabricSummary fabric =
      summary.fabric && summary.fabric->final ? *summary.fabric->final : report::FabricSummary{};
  figures.fabric_anisotropy = fabric.anisotropy;
  figures.coordination_per_clump = fabric.coordination_per_clump;
  const CsvTable series = read_csv(member_directory / "series.csv");
  if (series.header.empty()) throw std::runtime_error("cannot read " + series.path.string());
  const std::size_t stage = series.required_column("stage"), displacement = series.required_column("shear_displacement"),
                    normal_force = series.required_column("F_N");
  double force_sum = 0.0;
  std::size_t records = 0;
  for (const auto& cells : series.rows) {
    if (!series.complete(cells) || cells[stage] != "shear") continue;  // a row being written
    const double x = csv_number(cells[displacement]);
    if (x < window[0] || x > window[1]) continue;
    force_sum += csv_number(cells[normal_force]);
    ++records;
  }
  figures.normal_stress = records > 0 ? force_sum / static_cast<double>(records) / area : 0.0;
  return figures;
}

void write_exit_record(const fs::path& path, const MemberOutcome& outcome) {
  const nlohmann::json record{{"exit_code", outcome.exit_code}, {"wall_time_s", outcome.wall_time_s},
                              {"status", status_name(outcome.status)}};
  report::write_file_atomically(path.string(), record.dump(2) + "\n");
}

std::optional<MemberOutcome> read_exit_record(const fs::path& path) {
  if (!fs::exists(path)) return std::nullopt;
  try {
    const nlohmann::json record = read_json_file(path);
    MemberOutcome outcome;
    outcome.exit_code = record.at("exit_code").get<int>();
    outcome.wall_time_s = record.at("wall_time_s").get<double>();
    return outcome;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void write_sweep_table(const fs::path& path, const StudySpec& study, const std::vector<StudyMember>& members,
                       const std::vector<MemberOutcome>& outcomes) {
  std::string text = "member,point";
  for (const auto& axis : study.axes) text += fmt::format(",{}", csv_cell(axis));
  text += ",seed";
  for (const char* name : kFigureNames) text += std::string(",") + name;
  text += ",normal_stress,wall_time_s,exit_code,status\n";
  for (std::size_t m = 0; m < members.size(); ++m) {
    const StudyMember& member = members[m];
    const MemberOutcome& outcome = outcomes[m];
    text += member.name + "," + std::to_string(member.point);
    for (const auto& axis : study.axes) {
      const scene::Json* value = study.points[member.point].find(axis);
      text += fmt::format(",{}", value ? csv_cell(value->is_string() ? value->get<std::string>() : value->dump()) : "");
    }
    text += fmt::format(",{}", member.seed);
    if (outcome.figures) {
      for (const double value : figure_values(*outcome.figures)) text += fmt::format(",{:.17g}", value);
      text += fmt::format(",{:.17g}", outcome.figures->normal_stress);
    } else {
      text += std::string(kFigureCount + 1, ',');
    }
    text += fmt::format(",{:.6g},{},{}\n", outcome.wall_time_s, outcome.exit_code, status_name(outcome.status));
  }
  report::write_file_atomically(path.string(), text);
}

std::vector<PointAggregate> aggregate_points(const StudySpec& study, const std::vector<StudyMember>& members,
                                             const std::vector<MemberOutcome>& outcomes) {
  std::vector<PointAggregate> points(study.points.size());
  std::vector<std::vector<std::array<double, kFigureCount>>> samples(study.points.size());
  for (std::size_t m = 0; m < members.size(); ++m) {
    PointAggregate& point = points[members[m].point];
    if (outcomes[m].status == MemberStatus::failed) ++point.failed;
    if (!outcomes[m].figures) continue;
    ++point.finished;
    samples[members[m].point].push_back(figure_values(*outcomes[m].figures));
    point.normal_stress += outcomes[m].figures->normal_stress;
  }
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto& values = samples[p];
    const double n = static_cast<double>(values.size());
    if (values.empty()) continue;
    points[p].normal_stress /= n;
    for (std::size_t f = 0; f < kFigureCount; ++f) {
      double sum = 0.0;
      for (const auto& v : values) sum += v[f];
      const double mean = sum / n;
      double squares = 0.0;
      for (const auto& v : values) squares += (v[f] - mean) * (v[f] - mean);
      points[p].mean[f] = mean;
      points[p].deviation[f] = values.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
    }
  }
  return points;
}

std::optional<MohrCoulombFit> fit_mohr_coulomb(const std::vector<double>& sigma, const std::vector<double>& tau) {
  // Ordinary least squares of tau on sigma: slope = cov(sigma, tau) / var(sigma).
  const std::size_t n = sigma.size();
  if (n < 2 || tau.size() != n) return std::nullopt;
  double sigma_mean = 0.0, tau_mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sigma_mean += sigma[i] / static_cast<double>(n);
    tau_mean += tau[i] / static_cast<double>(n);
  }
  double covariance = 0.0, sigma_variance = 0.0, tau_variance = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    covariance += (sigma[i] - sigma_mean) * (tau[i] - tau_mean);
    sigma_variance += (sigma[i] - sigma_mean) * (sigma[i] - sigma_mean);
    tau_variance += (tau[i] - tau_mean) * (tau[i] - tau_mean);
  }
  if (sigma_variance <= 1e-12 * sigma_mean * sigma_mean * static_cast<double>(n)) return std::nullopt;
  const double slope = covariance / sigma_variance;
  MohrCoulombFit fit;
  fit.friction_angle_deg = std::atan(slope) * 180.0 / std::acos(-1.0);
  fit.cohesion = tau_mean - slope * sigma_mean;
  fit.r_squared = tau_variance > 0.0 ? covariance * covariance / (sigma_variance * tau_variance) : 1.0;
  fit.samples = n;
  return fit;
}

}  // namespace shearbox::study
