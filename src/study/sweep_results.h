// What a sweep's members gave: each member's outcome read back from its folder, the table of
// members (DIR/table.csv) and the aggregate per point over its packings.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/shear_curve.h"
#include "study/study_spec.h"

namespace shearbox::study {

// summary.json's figures of one direct-shear run (README "Outputs"), and the normal stress.
struct MemberFigures {
  double mu_b_mean = 0.0, mu_b_peak = 0.0, x_star_at_peak = 0.0, dilation_final = 0.0;
  double packing_fraction = 0.0, max_overlap_ratio = 0.0;
  // Force chains at the end of shear (protocol/force_chains.h); NaN when the summary has none.
  double strong_fraction = 0.0, tail_decay_rate = 0.0, mean_chain_bodies = 0.0, longest_chain_span = 0.0;
  // The lab's figures (summary.json "lab", protocol/lab_figures.h): Pa, degrees, m.
  double tau_peak = 0.0, sigma_peak = 0.0, phi_peak_deg = 0.0, shear_displacement_at_peak = 0.0;
  double tau_residual = 0.0, sigma_residual = 0.0, phi_residual_deg = 0.0, psi_max_deg = 0.0;
  // The fabric at the end of shear (summary.json "fabric"/"final"); NaN when the summary has none.
  double fabric_anisotropy = 0.0, coordination_per_clump = 0.0;
  double normal_stress = 0.0;  // Pa: mean F_N over the averaging window / (length * width)
};
inline constexpr std::size_t kFigureCount = 20;  // the fields but normal_stress, the table's columns
inline constexpr std::array<const char*, kFigureCount> kFigureNames{
    "mu_b_mean",       "mu_b_peak",       "x_star_at_peak",    "dilation_final",   "packing_fraction",
    "max_overlap_ratio", "strong_fraction", "tail_decay_rate", "mean_chain_bodies", "longest_chain_span",
    "tau_peak", "sigma_peak", "phi_peak_deg", "shear_displacement_at_peak", "tau_residual", "sigma_residual",
    "phi_residual_deg", "psi_max_deg", "fabric_anisotropy", "coordination_per_clump"};
std::array<double, kFigureCount> figure_values(const MemberFigures& figures);

enum class MemberStatus { finished, failed, interrupted, not_run };
const char* status_name(MemberStatus status);

struct MemberOutcome {
  MemberStatus status = MemberStatus::not_run;
  int exit_code = -1;        // of `shearbox run`; -1 when not run (or ended by a signal)
  double wall_time_s = 0.0;  // spawn to exit, as the sweep measured it
  std::optional<MemberFigures> figures;  // when finished
};

// The figures of a finished member: summary.json, and series.csv for the normal stress over
// the window [from, to] of shear displacement (m) on a box of `area` (m^2).
MemberFigures read_member_figures(const std::filesystem::path& member_directory,
                                  const std::array<double, 2>& window, double area);

// The exit record DIR/logs/NAME.json (exit code, wall time) the sweep writes after each member,
// so a resumed sweep reports the members it skips as they ended.
void write_exit_record(const std::filesystem::path& path, const MemberOutcome& outcome);
std::optional<MemberOutcome> read_exit_record(const std::filesystem::path& path);

// DIR/table.csv: one row per member: member, the point's axis values, seed, the figures,
// wall_time_s, exit_code, status.
void write_sweep_table(const std::filesystem::path& path, const StudySpec& study,
                       const std::vector<StudyMember>& members, const std::vector<MemberOutcome>& outcomes);

// Mean and sample standard deviation (n - 1; 0 for one value) of each figure over the finished
// packings of a point.
struct PointAggregate {
  std::size_t finished = 0, failed = 0;
  std::array<double, kFigureCount> mean{}, deviation{};
  double normal_stress = 0.0;  // mean, Pa
};
std::vector<PointAggregate> aggregate_points(const StudySpec& study, const std::vector<StudyMember>& members,
                                             const std::vector<MemberOutcome>& outcomes);

// Least squares tau = cohesion + sigma tan(friction_angle) over (sigma, tau) pairs.
struct MohrCoulombFit {
  double friction_angle_deg = 0.0;
  double cohesion = 0.0;  // Pa
  double r_squared = 0.0;
  std::size_t samples = 0;
};
// Needs two distinct normal stresses; std::nullopt otherwise.
std::optional<MohrCoulombFit> fit_mohr_coulomb(const std::vector<double>& sigma, const std::vector<double>& tau);

}  // namespace shearbox::study
