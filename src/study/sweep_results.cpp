#include "study/sweep_results.h"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "report/atomic_file.h"

namespace shearbox::report {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
  return cells;
}

std::size_t column_index(const std::vector<std::string>& header, const std::string& name, const fs::path& path) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw std::runtime_error(path.string() + ": no column \"" + name + "\"");
}

// Calls row(cells) for each shear-stage row of series.csv, with the indices of `names`.
template <typename Row>
void for_each_shear_row(const fs::path& series_csv, const std::vector<std::string>& names, Row&& row) {
  std::ifstream file(series_csv);
  if (!file) throw std::runtime_error("cannot read " + series_csv.string());
  std::string line;
  std::getline(file, line);
  const std::vector<std::string> header = split_csv_line(line);
  const std::size_t stage = column_index(header, "stage", series_csv);
  std::vector<std::size_t> columns;
  for (const auto& name : names) columns.push_back(column_index(header, name, series_csv));
  std::vector<double> values(names.size());
  while (std::getline(file, line)) {
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != header.size() || cells[stage] != "shear") continue;  // a row being written
    for (std::size_t i = 0; i < columns.size(); ++i) values[i] = std::stod(cells[columns[i]]);
    row(values);
  }
}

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

bool member_finished(const fs::path& member_directory) {
  const fs::path summary = member_directory / "summary.json";
  if (!fs::exists(summary)) return false;
  try {
    const nlohmann::json json = read_json_file(summary);
    return json.contains("interrupted") && json["interrupted"].is_boolean() && !json["interrupted"].get<bool>();
  } catch (const std::exception&) {
    return false;
  }
}

MemberFigures read_member_figures(const fs::path& member_directory, const std::array<double, 2>& window,
                                  double area) {
  const nlohmann::json summary = read_json_file(member_directory / "summary.json");
  MemberFigures figures;
  figures.mu_b_mean = summary.at("mu_b_mean").get<double>();
  figures.mu_b_peak = summary.at("mu_b_peak").get<double>();
  figures.x_star_at_peak = summary.at("x_star_at_peak").get<double>();
  figures.dilation_final = summary.at("dilation_final").get<double>();
  figures.packing_fraction = summary.at("packing_fraction").get<double>();
  figures.max_overlap_ratio = summary.at("max_overlap_ratio").get<double>();
  // The figures of blocks a summary may lack (force chains of an interrupted run, the final
  // fabric likewise; every block the lab figures added, in a summary written before them): NaN then.
  struct BlockFigure {
    double MemberFigures::*field;
    std::vector<const char*> path;  // keys from the summary's root
  };
  const BlockFigure block_figures[] = {
      {&MemberFigures::strong_fraction, {"force_chains", "strong_fraction"}},
      {&MemberFigures::tail_decay_rate, {"force_chains", "tail_decay_rate"}},
      {&MemberFigures::mean_chain_bodies, {"force_chains", "mean_chain_bodies"}},
      {&MemberFigures::longest_chain_span, {"force_chains", "longest_chain_span"}},
      {&MemberFigures::tau_peak, {"lab", "tau_peak"}},
      {&MemberFigures::sigma_peak, {"lab", "sigma_peak"}},
      {&MemberFigures::phi_peak_deg, {"lab", "phi_peak_deg"}},
      {&MemberFigures::shear_displacement_at_peak, {"lab", "shear_displacement_at_peak"}},
      {&MemberFigures::tau_residual, {"lab", "tau_residual"}},
      {&MemberFigures::sigma_residual, {"lab", "sigma_residual"}},
      {&MemberFigures::phi_residual_deg, {"lab", "phi_residual_deg"}},
      {&MemberFigures::psi_max_deg, {"lab", "psi_max_deg"}},
      {&MemberFigures::fabric_anisotropy, {"fabric", "final", "anisotropy"}},
      {&MemberFigures::coordination_per_clump, {"fabric", "final", "coordination_per_clump"}},
  };
  for (const BlockFigure& figure : block_figures) {
    const nlohmann::json* value = &summary;
    for (const char* key : figure.path) value = value && value->contains(key) ? &(*value)[key] : nullptr;
    figures.*figure.field = value ? value->get<double>() : std::numeric_limits<double>::quiet_NaN();
  }
  double force_sum = 0.0;
  std::size_t records = 0;
  for_each_shear_row(member_directory / "series.csv", {"shear_displacement", "F_N"}, [&](const std::vector<double>& v) {
    if (v[0] < window[0] || v[0] > window[1]) return;
    force_sum += v[1];
    ++records;
  });
  figures.normal_stress = records > 0 ? force_sum / static_cast<double>(records) / area : 0.0;
  return figures;
}

void write_exit_record(const fs::path& path, const MemberOutcome& outcome) {
  const nlohmann::json record{{"exit_code", outcome.exit_code}, {"wall_time_s", outcome.wall_time_s},
                              {"status", status_name(outcome.status)}};
  write_file_atomically(path.string(), record.dump(2) + "\n");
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
  write_file_atomically(path.string(), text);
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

ShearCurve read_shear_curve(const fs::path& series_csv) {
  ShearCurve curve;
  for_each_shear_row(series_csv, {"x_star", "mu_b", "z_star"}, [&](const std::vector<double>& v) {
    curve.x_star.push_back(v[0]);
    curve.mu_b.push_back(v[1]);
    curve.z_star.push_back(v[2]);
  });
  return curve;
}

}  // namespace shearbox::report
