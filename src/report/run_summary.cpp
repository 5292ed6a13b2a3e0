#include "report/run_summary.h"

#include <fmt/format.h>

#include <cstdio>

#include "report/atomic_file.h"
#include "scene/scene_names.h"
#include "scene/scene_parser.h"

namespace shearbox::report {
namespace {

nlohmann::json energy_json(const protocol::MechanicalEnergy& e) {
  return {{"translational", e.translational}, {"rotational", e.rotational}, {"potential", e.potential},
          {"elastic", e.elastic ? nlohmann::json(*e.elastic) : nlohmann::json(nullptr)}, {"total", e.total()}};
}

// What every run reports: the engine, its speed, and where the result came from.
nlohmann::json run_summary(const char* protocol, std::int64_t steps_taken, double wall_time_s,
                           const protocol::Engine& engine, const scene::SceneSpec& scene) {
  const protocol::EngineInfo info = engine.info();
  const double steps = static_cast<double>(steps_taken);
  const double bodies = static_cast<double>(engine.bodies().position.size());
  const double per_second = wall_time_s > 0.0 ? 1.0 / wall_time_s : 0.0;
  nlohmann::json summary;
  summary["backend"] = engine.backend_name();
  summary["scalar_bytes"] = info.scalar_bytes;
  summary["protocol"] = protocol;
  summary["steps"] = steps_taken;
  summary["time_step"] = engine.time_step();
  summary["time_step_limit"] = info.time_step_limit;
  summary["rayleigh_time_step"] = info.rayleigh_time_step;
  summary["simulated_time"] = engine.time();
  summary["threads"] = info.threads;
  summary["bodies"] = static_cast<std::int64_t>(bodies);
  summary["spheres"] = engine.sphere_count();
  summary["wall_time_s"] = wall_time_s;
  summary["sphere_steps_per_s"] = static_cast<double>(engine.sphere_count()) * steps * per_second;
  summary["body_steps_per_s"] = bodies * steps * per_second;
  summary["neighbour_rebuilds"] = info.neighbour_rebuilds;
  summary["provenance"] = {{"version", SHEARBOX_VERSION},
                           {"git_commit", SHEARBOX_GIT_COMMIT},
                           {"scene_hash", scene::scene_hash(scene)}};
  return summary;
}

// The model range of the contact laws: Hertz (and the linear law calibrated on it) assumes
// overlaps small against the radius. Two flags against kModelRangeOverlapRatio: the 99th
// percentile of the overlap ratio in some stage (the free run: the run) above it, i.e. more than
// 1 % of the contacts sampled there beyond it; and the largest overlap of those stages above it.
// Direct shear's growth stage is left out: grains inflated in a closed box overlap by
// construction before they settle, which says nothing of the loads the test applies.
nlohmann::json model_range_json(const std::vector<std::pair<std::string, double>>& p99_per_stage, double max_ratio) {
  std::string worst_stage;
  double worst_p99 = 0.0;
  for (const auto& [stage, p99] : p99_per_stage)
    if (worst_stage.empty() || p99 > worst_p99) {
      worst_stage = stage;
      worst_p99 = p99;
    }
  return {{"overlap_threshold", kModelRangeOverlapRatio},
          {"overlap_above_10_percent", worst_p99 > kModelRangeOverlapRatio},
          {"max_overlap_above_10_percent", max_ratio > kModelRangeOverlapRatio},
          {"worst_stage", worst_stage},
          {"worst_stage_overlap_ratio_p99", worst_p99},
          {"max_overlap_ratio", max_ratio}};
}

}  // namespace

std::string model_range_warning(const nlohmann::json& summary) {
  if (!summary.contains("model_range")) return {};
  const nlohmann::json& range = summary["model_range"];
  const bool p99 = range.value("overlap_above_10_percent", false);
  const bool max = range.value("max_overlap_above_10_percent", false);
  if (!p99 && !max) return {};
  return fmt::format(
      "warning: the contact model left its valid range: overlaps above {:g} % of the radius ({}: largest {:.3g}, 99th "
      "percentile {:.3g} in {}); results at these loads are outside what Hertz contact describes",
      100.0 * kModelRangeOverlapRatio, p99 ? "99th percentile and largest" : "largest only",
      range.value("max_overlap_ratio", 0.0), range.value("worst_stage_overlap_ratio_p99", 0.0),
      range.value("worst_stage", std::string()));
}

nlohmann::json free_run_summary(const protocol::FreeRunResult& result, const protocol::Engine& engine,
                                const scene::SceneSpec& scene) {
  nlohmann::json summary = run_summary("free", result.steps, result.wall_time_s, engine, scene);
  summary["interrupted"] = result.interrupted;
  summary["max_overlap_ratio"] = result.max_overlap_ratio;
  summary["max_overlap_ratio_p99"] = result.overlap_ratio_p99;
  summary["model_range"] = model_range_json({{"free", result.overlap_ratio_p99}}, result.max_overlap_ratio);
  // Without moving walls or external forces the loss is what damping and friction dissipated.
  summary["energy"] = {{"initial", energy_json(result.energy_initial)},
                       {"final", energy_json(result.energy_final)},
                       {"loss", result.energy_initial.total() - result.energy_final.total()}};
  return summary;
}

namespace {

// The lab's figures (lab_figures.h) and, where sigma varies (CV, CNS), the stress path.
nlohmann::json lab_json(const protocol::DirectShearResult& result, const scene::Protocol& protocol) {
  const protocol::LabFigures& lab = result.lab;
  nlohmann::json json{{"normal_control", std::string(scene::name_of(scene::kNormalControlNames, protocol.normal_control))},
                      {"tau_peak", lab.tau_peak},
                      {"sigma_peak", lab.sigma_peak},
                      {"phi_peak_deg", lab.phi_peak_deg},
                      {"shear_displacement_at_peak", lab.shear_displacement_at_peak},
                      {"residual_fraction", protocol.residual_fraction},
                      {"tau_residual", lab.tau_residual},
                      {"sigma_residual", lab.sigma_residual},
                      {"phi_residual_deg", lab.phi_residual_deg},
                      {"psi_max_deg", lab.psi_max_deg},
                      {"shear_displacement_at_psi_max", lab.shear_displacement_at_psi_max},
                      {"psi_smoothing_half_width", protocol::kDilationSmoothingFraction * protocol.shear_displacement}};
  if (protocol.normal_control == scene::NormalControl::constant_stiffness)
    json["normal_stiffness"] = protocol.normal_stiffness;
  if (protocol.normal_control != scene::NormalControl::constant_load) {
    nlohmann::json sigma = nlohmann::json::array();
    nlohmann::json tau = nlohmann::json::array();
    for (const protocol::ShearPathPoint& point : result.shear_path) {
      sigma.push_back(point.sigma);
      tau.push_back(point.tau);
    }
    json["stress_path"] = {{"sigma", sigma}, {"tau", tau}};
  }
  return json;
}

nlohmann::json fabric_json(const protocol::FabricFigures& fabric) {
  return {{"contacts", fabric.contacts},
          {"coordination_per_clump", fabric.coordination},
          {"tensor", fabric.tensor},
          {"anisotropy", fabric.anisotropy},
          {"principal_direction", fabric.principal_direction},
          {"principal_value", fabric.principal_value}};
}

}  // namespace

nlohmann::json direct_shear_summary(const protocol::DirectShearResult& result, const protocol::Engine& engine,
                                    const scene::SceneSpec& scene) {
  std::int64_t steps = 0;
  double wall_time = 0.0;
  double max_overlap = 0.0;
  nlohmann::json stages;
  nlohmann::json overlap_per_stage;
  std::vector<std::pair<std::string, double>> p99_per_stage;
  double max_overlap_after_growth = 0.0;
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    const auto& stage = result.stages[i];
    const char* name = protocol::stage_name(static_cast<protocol::ShearStage>(i));
    steps += stage.steps;
    wall_time += stage.wall_time_s;
    max_overlap = std::max(max_overlap, stage.max_overlap_ratio);
    overlap_per_stage[name] = stage.max_overlap_ratio;
    if (stage.steps > 0 && static_cast<protocol::ShearStage>(i) != protocol::ShearStage::growth) {
      p99_per_stage.emplace_back(name, stage.overlap_ratio_p99);
      max_overlap_after_growth = std::max(max_overlap_after_growth, stage.max_overlap_ratio);
    }
    stages[name] = {
        {"steps", stage.steps},
        {"wall_time_s", stage.wall_time_s},
        {"end_time", stage.end_time},
        {"max_overlap_ratio", stage.max_overlap_ratio},
        {"max_overlap_ratio_p99", stage.overlap_ratio_p99}};
  }
  nlohmann::json summary = run_summary("direct_shear", steps, wall_time, engine, scene);
  summary["interrupted"] = result.interrupted;
  summary["mu_b_mean"] = result.mu_b_mean;
  summary["mu_b_peak"] = result.mu_b_peak;
  summary["x_star_at_peak"] = result.x_star_at_peak;
  summary["dilation_final"] = result.dilation_final;
  summary["packing_fraction"] = result.packing_fraction;
  summary["coordination_number"] = result.coordination_number;
  if (!result.interrupted) {  // the shear's last step
    const protocol::ForceChainFigures& chains = result.force_chains;
    summary["force_chains"] = {{"contacts", chains.contacts},
                               {"mean_force", chains.mean_force},
                               {"strong_fraction", chains.strong_fraction},
                               {"strong_force_share", chains.strong_force_share},
                               {"largest_force_ratio", chains.largest_force_ratio},
                               {"tail_decay_rate", chains.tail_decay_rate},
                               {"chains", chains.chains},
                               {"mean_chain_bodies", chains.mean_chain_bodies},
                               {"longest_chain_bodies", chains.longest_chain_bodies},
                               {"mean_chain_span", chains.mean_chain_span},
                               {"longest_chain_span", chains.longest_chain_span}};
  }
  summary["lab"] = lab_json(result, scene.protocol);
  summary["fabric"] = {{"after_loading", fabric_json(result.fabric_after_loading)},
                       {"at_peak", fabric_json(result.fabric_at_peak)}};
  if (!result.interrupted) summary["fabric"]["final"] = fabric_json(result.fabric_final);
  summary["kinetic_energy"] = {{"after_loading", result.kinetic_energy_after_loading},
                               {"final", result.kinetic_energy_final}};
  summary["escaped_particles"] = result.escaped_particles;
  summary["loading_converged"] = result.loading_converged;
  summary["mean_diameter"] = result.mean_diameter;
  summary["plate_z_after_loading"] = result.plate_z_after_loading;
  summary["reequilibration_plate_change"] = result.reequilibration_plate_change;
  summary["max_overlap_ratio"] = max_overlap;
  summary["max_overlap_ratio_per_stage"] = overlap_per_stage;
  summary["model_range"] = model_range_json(p99_per_stage, max_overlap_after_growth);
  summary["stages"] = stages;
  summary["checks"] = {{"plate_force_mean", result.plate_force_mean},
                       {"plate_force_error", result.plate_force_error},
                       {"lower_box_force_x_mean", result.lower_box_force_x_mean},
                       {"shear_balance_error", result.shear_balance_error}};
  return summary;
}

void write_summary(const std::string& directory, const nlohmann::json& summary) {
  write_file_atomically(directory + "/summary.json", summary.dump(2) + "\n");
  if (const std::string warning = model_range_warning(summary); !warning.empty())
    std::fprintf(stderr, "%s\n", warning.c_str());
}

}  // namespace shearbox::report
