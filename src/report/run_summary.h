// summary.json of a run: what ran, how fast, how well (names are a contract, README "Outputs").
//
// One schema both ways: `RunSummary` is the typed summary, and each of its structs has one field
// list, `describe(fields, value)`, naming every member with its JSON key. The writer
// (`summary_json`) and the reader (`parse_run_summary`) both walk these lists, so a key is spelt
// once. Rules of the walk: a double that is NaN is written as null and null reads back as NaN; an
// empty std::optional is left out (and an absent key leaves it empty); a key absent on reading
// leaves the member at its default (NaN for the figures), so a summary of an older shearbox, or of
// LIGGGHTS, which measures less, reads with NaN where it says nothing.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/engine.h"
#include "protocol/direct_shear.h"
#include "protocol/free_protocol.h"
#include "scene/scene_spec.h"

namespace shearbox::report {

inline constexpr double kNotMeasured = NAN;

struct Provenance {
  std::string version, git_commit, scene_hash;
};

struct StageSummary {
  std::int64_t steps = 0;
  double wall_time_s = kNotMeasured, end_time = kNotMeasured;  // s; end_time simulated
  double max_overlap_ratio = kNotMeasured, max_overlap_ratio_p99 = kNotMeasured;
};

struct EnergySummary {  // J
  double translational = kNotMeasured, rotational = kNotMeasured, potential = kNotMeasured;
  double elastic = kNotMeasured;  // null where the engine cannot say (EngineCapabilities::elastic_energy)
  double total = kNotMeasured;    // the known parts
};

struct EnergyBalance {
  EnergySummary initial, final;
  double loss = kNotMeasured;  // J, initial - final total
};

struct ModelRangeSummary {
  double overlap_threshold = kNotMeasured;  // overlap / radius
  bool overlap_above_10_percent = false;    // a stage's 99th percentile above the threshold
  bool max_overlap_above_10_percent = false;
  std::string worst_stage;
  double worst_stage_overlap_ratio_p99 = kNotMeasured, max_overlap_ratio = kNotMeasured;
};

struct ForceChainsSummary {  // protocol/force_chains.h
  std::int64_t contacts = 0;
  double mean_force = kNotMeasured, strong_fraction = kNotMeasured, strong_force_share = kNotMeasured;
  double largest_force_ratio = kNotMeasured, tail_decay_rate = kNotMeasured;
  std::int64_t chains = 0;
  double mean_chain_bodies = kNotMeasured;
  std::int64_t longest_chain_bodies = 0;
  double mean_chain_span = kNotMeasured, longest_chain_span = kNotMeasured;
};

struct StressPathSummary {
  std::vector<double> sigma, tau;  // Pa
};

struct LabSummary {  // protocol/lab_figures.h: Pa, degrees, m
  std::string normal_control;
  double tau_peak = kNotMeasured, sigma_peak = kNotMeasured, phi_peak_deg = kNotMeasured;
  double shear_displacement_at_peak = kNotMeasured, residual_fraction = kNotMeasured;
  double tau_residual = kNotMeasured, sigma_residual = kNotMeasured, phi_residual_deg = kNotMeasured;
  double psi_max_deg = kNotMeasured, shear_displacement_at_psi_max = kNotMeasured;
  double psi_smoothing_half_width = kNotMeasured;
  std::optional<double> normal_stiffness;       // N/m, constant normal stiffness only
  std::optional<StressPathSummary> stress_path;  // where sigma varies (CV, CNS)
};

struct FabricSummary {  // protocol/fabric.h
  std::int64_t contacts = 0;
  double coordination_per_clump = kNotMeasured;
  std::array<double, 6> tensor{kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
  double anisotropy = kNotMeasured;
  std::array<double, 3> principal_direction{kNotMeasured, kNotMeasured, kNotMeasured};
  double principal_value = kNotMeasured;
};

struct FabricBlock {
  FabricSummary after_loading, at_peak;
  std::optional<FabricSummary> final;  // at the end of shear; absent when interrupted
};

struct KineticEnergySummary {
  double after_loading = kNotMeasured, final = kNotMeasured;  // J
};

struct ChecksSummary {
  double plate_force_mean = kNotMeasured, plate_force_error = kNotMeasured;
  double lower_box_force_x_mean = kNotMeasured, shear_balance_error = kNotMeasured;
};

struct RunSummary {
  // Every run.
  std::string backend, protocol;  // protocol "free" or "direct_shear"
  int scalar_bytes = 8, threads = 1;
  std::int64_t steps = 0, bodies = 0, spheres = 0, neighbour_rebuilds = 0;
  double time_step = kNotMeasured, time_step_limit = kNotMeasured, rayleigh_time_step = kNotMeasured;  // s
  double simulated_time = kNotMeasured, wall_time_s = kNotMeasured;                                   // s
  double sphere_steps_per_s = kNotMeasured, body_steps_per_s = kNotMeasured;
  Provenance provenance;
  // A summary that does not say it finished did not (README "The --out folder").
  bool interrupted = true;
  double max_overlap_ratio = kNotMeasured;
  ModelRangeSummary model_range;
  // free only.
  std::optional<double> max_overlap_ratio_p99;
  std::optional<EnergyBalance> energy;
  // direct_shear only.
  double mu_b_mean = kNotMeasured, mu_b_peak = kNotMeasured, x_star_at_peak = kNotMeasured;
  double dilation_final = kNotMeasured, packing_fraction = kNotMeasured, coordination_number = kNotMeasured;
  std::optional<ForceChainsSummary> force_chains;  // absent when interrupted
  std::optional<LabSummary> lab;
  std::optional<FabricBlock> fabric;
  std::optional<KineticEnergySummary> kinetic_energy;
  std::int64_t escaped_particles = 0;
  bool loading_converged = false;
  double mean_diameter = kNotMeasured, plate_z_after_loading = kNotMeasured;  // m
  double reequilibration_plate_change = kNotMeasured;                         // m
  double plate_force_after_growth = kNotMeasured;  // N, on the held plate; not measured without growth
  double plate_rise_in_loading = kNotMeasured;     // m, the largest rise above the lowest point so far
  std::map<std::string, double> max_overlap_ratio_per_stage;
  std::map<std::string, StageSummary> stages;  // growth, loading, shear
  std::optional<ChecksSummary> checks;

  bool finished() const { return !interrupted; }
};

// The field lists (the schema). `f(key, member)` for each member; `f.wants(condition)` says
// whether a block conditional on the protocol is walked (the writer: when the condition holds;
// the reader: always, absent keys staying at their defaults).
template <class F> void describe(F& f, Provenance& p) {
  f("version", p.version); f("git_commit", p.git_commit); f("scene_hash", p.scene_hash);
}
template <class F> void describe(F& f, StageSummary& s) {
  f("steps", s.steps); f("wall_time_s", s.wall_time_s); f("end_time", s.end_time);
  f("max_overlap_ratio", s.max_overlap_ratio); f("max_overlap_ratio_p99", s.max_overlap_ratio_p99);
}
template <class F> void describe(F& f, EnergySummary& e) {
  f("translational", e.translational); f("rotational", e.rotational); f("potential", e.potential);
  f("elastic", e.elastic); f("total", e.total);
}
template <class F> void describe(F& f, EnergyBalance& e) { f("initial", e.initial); f("final", e.final); f("loss", e.loss); }
template <class F> void describe(F& f, ModelRangeSummary& m) {
  f("overlap_threshold", m.overlap_threshold); f("overlap_above_10_percent", m.overlap_above_10_percent);
  f("max_overlap_above_10_percent", m.max_overlap_above_10_percent); f("worst_stage", m.worst_stage);
  f("worst_stage_overlap_ratio_p99", m.worst_stage_overlap_ratio_p99); f("max_overlap_ratio", m.max_overlap_ratio);
}
template <class F> void describe(F& f, ForceChainsSummary& c) {
  f("contacts", c.contacts); f("mean_force", c.mean_force); f("strong_fraction", c.strong_fraction);
  f("strong_force_share", c.strong_force_share); f("largest_force_ratio", c.largest_force_ratio);
  f("tail_decay_rate", c.tail_decay_rate); f("chains", c.chains); f("mean_chain_bodies", c.mean_chain_bodies);
  f("longest_chain_bodies", c.longest_chain_bodies); f("mean_chain_span", c.mean_chain_span);
  f("longest_chain_span", c.longest_chain_span);
}
template <class F> void describe(F& f, StressPathSummary& s) { f("sigma", s.sigma); f("tau", s.tau); }
template <class F> void describe(F& f, LabSummary& l) {
  f("normal_control", l.normal_control); f("tau_peak", l.tau_peak); f("sigma_peak", l.sigma_peak);
  f("phi_peak_deg", l.phi_peak_deg); f("shear_displacement_at_peak", l.shear_displacement_at_peak);
  f("residual_fraction", l.residual_fraction); f("tau_residual", l.tau_residual);
  f("sigma_residual", l.sigma_residual); f("phi_residual_deg", l.phi_residual_deg); f("psi_max_deg", l.psi_max_deg);
  f("shear_displacement_at_psi_max", l.shear_displacement_at_psi_max);
  f("psi_smoothing_half_width", l.psi_smoothing_half_width); f("normal_stiffness", l.normal_stiffness);
  f("stress_path", l.stress_path);
}
template <class F> void describe(F& f, FabricSummary& s) {
  f("contacts", s.contacts); f("coordination_per_clump", s.coordination_per_clump); f("tensor", s.tensor);
  f("anisotropy", s.anisotropy); f("principal_direction", s.principal_direction);
  f("principal_value", s.principal_value);
}
template <class F> void describe(F& f, FabricBlock& b) {
  f("after_loading", b.after_loading); f("at_peak", b.at_peak); f("final", b.final);
}
template <class F> void describe(F& f, KineticEnergySummary& k) { f("after_loading", k.after_loading); f("final", k.final); }
template <class F> void describe(F& f, ChecksSummary& c) {
  f("plate_force_mean", c.plate_force_mean); f("plate_force_error", c.plate_force_error);
  f("lower_box_force_x_mean", c.lower_box_force_x_mean); f("shear_balance_error", c.shear_balance_error);
}
template <class F> void describe(F& f, RunSummary& s) {
  f("backend", s.backend); f("scalar_bytes", s.scalar_bytes); f("protocol", s.protocol); f("steps", s.steps);
  f("time_step", s.time_step); f("time_step_limit", s.time_step_limit); f("rayleigh_time_step", s.rayleigh_time_step);
  f("simulated_time", s.simulated_time); f("threads", s.threads); f("bodies", s.bodies); f("spheres", s.spheres);
  f("wall_time_s", s.wall_time_s); f("sphere_steps_per_s", s.sphere_steps_per_s);
  f("body_steps_per_s", s.body_steps_per_s); f("neighbour_rebuilds", s.neighbour_rebuilds);
  f("provenance", s.provenance); f("interrupted", s.interrupted); f("max_overlap_ratio", s.max_overlap_ratio);
  f("model_range", s.model_range);
  f("max_overlap_ratio_p99", s.max_overlap_ratio_p99); f("energy", s.energy);
  if (f.wants(s.protocol == "direct_shear")) {
    f("mu_b_mean", s.mu_b_mean); f("mu_b_peak", s.mu_b_peak); f("x_star_at_peak", s.x_star_at_peak);
    f("dilation_final", s.dilation_final); f("packing_fraction", s.packing_fraction);
    f("coordination_number", s.coordination_number); f("force_chains", s.force_chains); f("lab", s.lab);
    f("fabric", s.fabric); f("kinetic_energy", s.kinetic_energy); f("escaped_particles", s.escaped_particles);
    f("loading_converged", s.loading_converged); f("mean_diameter", s.mean_diameter);
    f("plate_z_after_loading", s.plate_z_after_loading);
    f("reequilibration_plate_change", s.reequilibration_plate_change);
    f("plate_force_after_growth", s.plate_force_after_growth);
    f("plate_rise_in_loading", s.plate_rise_in_loading);
    f("max_overlap_ratio_per_stage", s.max_overlap_ratio_per_stage); f("stages", s.stages); f("checks", s.checks);
  }
}

// The summary as summary.json holds it, and back (unknown keys are ignored on reading).
nlohmann::json summary_json(const RunSummary& summary);
RunSummary parse_run_summary(const nlohmann::json& json);

RunSummary free_run_summary(const protocol::FreeRunResult& result, const protocol::Engine& engine,
                            const scene::SceneSpec& scene);

RunSummary direct_shear_summary(const protocol::DirectShearResult& result, const protocol::Engine& engine,
                                const scene::SceneSpec& scene);

// Overlap / radius beyond which a summary flags the contact model as out of its range
// (summary.json "model_range", README "Outputs").
inline constexpr double kModelRangeOverlapRatio = 0.1;

// The stderr line for a summary whose model_range flags are set; empty when they are not.
std::string model_range_warning(const RunSummary& summary);

// A plate thrown up in loading by more than this many mean diameters is warned about.
inline constexpr double kPlateThrowDiameters = 1.0;
// The stderr line for a run whose plate rose more than kPlateThrowDiameters D in loading (the
// energy a packing stores against the held plate in growth); empty otherwise.
std::string plate_throw_warning(const RunSummary& summary);

// summary.json in `directory`, written atomically; prints both warnings to stderr. The JSON
// form is that of a backend that writes its own summary (adapters/liggghts): it is warned about
// through the same schema.
void write_summary(const std::string& directory, const RunSummary& summary);
void write_summary(const std::string& directory, const nlohmann::json& summary);

}  // namespace shearbox::report
