#include "report/run_summary.h"

#include <fmt/format.h>

#include <cstdio>

#include "report/atomic_file.h"
#include "report/build_provenance.h"
#include "scene/scene_names.h"
#include "scene/scene_parser.h"

namespace shearbox::report {
namespace {

template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};
template <class T> struct is_string_map : std::false_type {};
template <class T> struct is_string_map<std::map<std::string, T>> : std::true_type {};
template <class T> struct is_sequence : std::false_type {};
template <class T> struct is_sequence<std::vector<T>> : std::true_type {};
template <class T, std::size_t N> struct is_sequence<std::array<T, N>> : std::true_type {};

// Walks a field list into a JSON object (the rules in run_summary.h).
class JsonWriter {
 public:
  explicit JsonWriter(nlohmann::json& json) : json_(json) {}
  bool wants(bool condition) const { return condition; }
  template <class T> void operator()(const char* key, const T& value) {
    if constexpr (is_optional<T>::value) {
      if (value) put(json_[key], *value);
    } else {
      put(json_[key], value);
    }
  }

 private:
  template <class T> static void put(nlohmann::json& json, const T& value) {
    if constexpr (is_string_map<T>::value) {
      json = nlohmann::json::object();
      for (const auto& [name, item] : value) put(json[name], item);
    } else if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string> && !is_sequence<T>::value) {
      json = nlohmann::json::object();
      JsonWriter inner(json);
      describe(inner, const_cast<T&>(value));  // the writer only reads
    } else {
      json = value;  // a NaN double is dumped as null
    }
  }
  nlohmann::json& json_;
};

// Walks a field list out of a JSON object: an absent key, or a value of another type, leaves the
// member as it is; null reads as NaN into a double.
class JsonReader {
 public:
  explicit JsonReader(const nlohmann::json& json) : json_(json) {}
  bool wants(bool /*condition*/) const { return true; }
  template <class T> void operator()(const char* key, T& value) {
    const auto found = json_.find(key);
    if (found != json_.end()) get(*found, value);
  }

 private:
  template <class T> static void get(const nlohmann::json& json, T& value) {
    if constexpr (is_optional<T>::value) {
      if (json.is_null()) return;
      value.emplace();
      get(json, *value);
    } else if constexpr (is_string_map<T>::value) {
      if (json.is_object())
        for (const auto& [name, item] : json.items()) get(item, value[name]);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (json.is_string()) value = json.get<std::string>();
    } else if constexpr (std::is_same_v<T, bool>) {
      if (json.is_boolean()) value = json.get<bool>();
    } else if constexpr (std::is_floating_point_v<T>) {
      value = json.is_number() ? json.get<T>() : kNotMeasured;
    } else if constexpr (std::is_integral_v<T>) {
      if (json.is_number()) value = json.get<T>();
    } else if constexpr (is_sequence<T>::value) {
      if (!json.is_array()) return;
      if constexpr (std::is_same_v<T, std::vector<double>>) value.assign(json.size(), kNotMeasured);
      for (std::size_t i = 0; i < std::min(value.size(), json.size()); ++i) get(json[i], value[i]);
    } else {
      if (!json.is_object()) return;
      JsonReader inner(json);
      describe(inner, value);
    }
  }
  const nlohmann::json& json_;
};

}  // namespace

nlohmann::json summary_json(const RunSummary& summary) {
  nlohmann::json json = nlohmann::json::object();
  JsonWriter writer(json);
  describe(writer, const_cast<RunSummary&>(summary));
  return json;
}

RunSummary parse_run_summary(const nlohmann::json& json) {
  RunSummary summary;
  if (!json.is_object()) return summary;
  JsonReader reader(json);
  describe(reader, summary);
  return summary;
}

namespace {

EnergySummary energy_summary(const protocol::MechanicalEnergy& e) {
  return {e.translational, e.rotational, e.potential, e.elastic.value_or(kNotMeasured), e.total()};
}

// What every run reports: the engine, its speed, and where the result came from.
RunSummary run_summary(const char* protocol, std::int64_t steps_taken, double wall_time_s,
                       const protocol::Engine& engine, const scene::SceneSpec& scene) {
  const protocol::EngineInfo info = engine.info();
  const double steps = static_cast<double>(steps_taken);
  const double bodies = static_cast<double>(engine.bodies().position.size());
  const double per_second = wall_time_s > 0.0 ? 1.0 / wall_time_s : 0.0;
  RunSummary summary;
  summary.backend = engine.backend_name();
  summary.scalar_bytes = info.scalar_bytes;
  summary.protocol = protocol;
  summary.steps = steps_taken;
  summary.time_step = engine.time_step();
  summary.time_step_limit = info.time_step_limit;
  summary.rayleigh_time_step = info.rayleigh_time_step;
  summary.simulated_time = engine.time();
  summary.threads = info.threads;
  summary.bodies = static_cast<std::int64_t>(bodies);
  summary.spheres = engine.sphere_count();
  summary.wall_time_s = wall_time_s;
  summary.sphere_steps_per_s = static_cast<double>(engine.sphere_count()) * steps * per_second;
  summary.body_steps_per_s = bodies * steps * per_second;
  summary.neighbour_rebuilds = info.neighbour_rebuilds;
  summary.provenance = {SHEARBOX_VERSION, build_git_commit(), scene::scene_hash(scene)};
  return summary;
}

// The model range of the contact laws: Hertz (and the linear law calibrated on it) assumes
// overlaps small against the radius. Two flags against kModelRangeOverlapRatio: the 99th
// percentile of the overlap ratio in some stage (the free run: the run) above it, i.e. more than
// 1 % of the contacts sampled there beyond it; and the largest overlap of those stages above it.
// Direct shear's growth stage is left out: grains inflated in a closed box overlap by
// construction before they settle, which says nothing of the loads the test applies.
ModelRangeSummary model_range(const std::vector<std::pair<std::string, double>>& p99_per_stage, double max_ratio) {
  std::string worst_stage;
  double worst_p99 = 0.0;
  for (const auto& [stage, p99] : p99_per_stage)
    if (worst_stage.empty() || p99 > worst_p99) {
      worst_stage = stage;
      worst_p99 = p99;
    }
  return {kModelRangeOverlapRatio, worst_p99 > kModelRangeOverlapRatio, max_ratio > kModelRangeOverlapRatio,
          worst_stage, worst_p99, max_ratio};
}

// The lab's figures (lab_figures.h) and, where sigma varies (CV, CNS), the stress path.
LabSummary lab_summary(const protocol::DirectShearResult& result, const scene::Protocol& protocol) {
  const protocol::LabFigures& lab = result.lab;
  LabSummary summary{std::string(scene::name_of(scene::kNormalControlNames, protocol.normal_control)),
                     lab.tau_peak,
                     lab.sigma_peak,
                     lab.phi_peak_deg,
                     lab.shear_displacement_at_peak,
                     protocol.residual_fraction,
                     lab.tau_residual,
                     lab.sigma_residual,
                     lab.phi_residual_deg,
                     lab.psi_max_deg,
                     lab.shear_displacement_at_psi_max,
                     protocol::kDilationSmoothingFraction * protocol.shear_displacement,
                     std::nullopt,
                     std::nullopt};
  if (protocol.normal_control == scene::NormalControl::constant_stiffness)
    summary.normal_stiffness = protocol.normal_stiffness;
  if (protocol.normal_control != scene::NormalControl::constant_load) {
    StressPathSummary path;
    for (const protocol::ShearPathPoint& point : result.shear_path) {
      path.sigma.push_back(point.sigma);
      path.tau.push_back(point.tau);
    }
    summary.stress_path = std::move(path);
  }
  return summary;
}

FabricSummary fabric_summary(const protocol::FabricFigures& fabric) {
  return {fabric.contacts,   fabric.coordination,        fabric.tensor,
          fabric.anisotropy, fabric.principal_direction, fabric.principal_value};
}

ForceChainsSummary force_chains_summary(const protocol::ForceChainFigures& chains) {
  return {chains.contacts,          chains.mean_force,        chains.strong_fraction,
          chains.strong_force_share, chains.largest_force_ratio, chains.tail_decay_rate,
          chains.chains,            chains.mean_chain_bodies, chains.longest_chain_bodies,
          chains.mean_chain_span,   chains.longest_chain_span};
}

}  // namespace

std::string model_range_warning(const RunSummary& summary) {
  const ModelRangeSummary& range = summary.model_range;
  const bool p99 = range.overlap_above_10_percent;
  const bool max = range.max_overlap_above_10_percent;
  if (!p99 && !max) return {};
  return fmt::format(
      "warning: the contact model left its valid range: overlaps above {:g} % of the radius ({}: largest {:.3g}, 99th "
      "percentile {:.3g} in {}); results at these loads are outside what Hertz contact describes",
      100.0 * kModelRangeOverlapRatio, p99 ? "99th percentile and largest" : "largest only",
      std::isnan(range.max_overlap_ratio) ? 0.0 : range.max_overlap_ratio,
      std::isnan(range.worst_stage_overlap_ratio_p99) ? 0.0 : range.worst_stage_overlap_ratio_p99, range.worst_stage);
}

std::string plate_throw_warning(const RunSummary& summary) {
  const double rise = summary.plate_rise_in_loading;
  if (!(rise > kPlateThrowDiameters * summary.mean_diameter)) return {};
  std::string cause;
  if (!std::isnan(summary.plate_force_after_growth))
    cause = fmt::format(" (the grown packing pushed the held plate with {:.3g} N)", summary.plate_force_after_growth);
  return fmt::format(
      "warning: the packing threw the plate {:.3g} mm ({:.2g} D) up when loading freed it{}: energy stored in growth "
      "against the plate, released at once; /protocol/growth/headroom 0.5 grows the packing with room above it",
      rise * 1e3, rise / summary.mean_diameter, cause);
}

RunSummary free_run_summary(const protocol::FreeRunResult& result, const protocol::Engine& engine,
                            const scene::SceneSpec& scene) {
  RunSummary summary = run_summary("free", result.steps, result.wall_time_s, engine, scene);
  summary.interrupted = result.interrupted;
  summary.max_overlap_ratio = result.max_overlap_ratio;
  summary.max_overlap_ratio_p99 = result.overlap_ratio_p99;
  summary.model_range = model_range({{"free", result.overlap_ratio_p99}}, result.max_overlap_ratio);
  // Without moving walls or external forces the loss is what damping and friction dissipated.
  summary.energy = EnergyBalance{energy_summary(result.energy_initial), energy_summary(result.energy_final),
                                 result.energy_initial.total() - result.energy_final.total()};
  return summary;
}

RunSummary direct_shear_summary(const protocol::DirectShearResult& result, const protocol::Engine& engine,
                                const scene::SceneSpec& scene) {
  std::int64_t steps = 0;
  double wall_time = 0.0;
  double max_overlap = 0.0;
  std::map<std::string, StageSummary> stages;
  std::map<std::string, double> overlap_per_stage;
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
    stages[name] = {stage.steps, stage.wall_time_s, stage.end_time, stage.max_overlap_ratio, stage.overlap_ratio_p99};
  }
  RunSummary summary = run_summary("direct_shear", steps, wall_time, engine, scene);
  summary.interrupted = result.interrupted;
  summary.mu_b_mean = result.mu_b_mean;
  summary.mu_b_peak = result.mu_b_peak;
  summary.x_star_at_peak = result.x_star_at_peak;
  summary.dilation_final = result.dilation_final;
  summary.packing_fraction = result.packing_fraction;
  summary.coordination_number = result.coordination_number;
  if (!result.interrupted) summary.force_chains = force_chains_summary(result.force_chains);  // the shear's last step
  summary.lab = lab_summary(result, scene.protocol);
  summary.fabric = FabricBlock{fabric_summary(result.fabric_after_loading), fabric_summary(result.fabric_at_peak),
                               std::nullopt};
  if (!result.interrupted) summary.fabric->final = fabric_summary(result.fabric_final);
  summary.kinetic_energy = KineticEnergySummary{result.kinetic_energy_after_loading, result.kinetic_energy_final};
  summary.escaped_particles = result.escaped_particles;
  summary.loading_converged = result.loading_converged;
  summary.mean_diameter = result.mean_diameter;
  summary.plate_z_after_loading = result.plate_z_after_loading;
  summary.reequilibration_plate_change = result.reequilibration_plate_change;
  if (result.stages[static_cast<std::size_t>(protocol::ShearStage::growth)].steps > 0)
    summary.plate_force_after_growth = result.plate_force_after_growth;
  if (result.stages[static_cast<std::size_t>(protocol::ShearStage::loading)].steps > 0)
    summary.plate_rise_in_loading = result.plate_rise_in_loading;
  summary.max_overlap_ratio = max_overlap;
  summary.max_overlap_ratio_per_stage = overlap_per_stage;
  summary.model_range = model_range(p99_per_stage, max_overlap_after_growth);
  summary.stages = stages;
  summary.checks = ChecksSummary{result.plate_force_mean, result.plate_force_error, result.lower_box_force_x_mean,
                                 result.shear_balance_error};
  return summary;
}

void write_summary(const std::string& directory, const RunSummary& summary) {
  write_summary(directory, summary_json(summary));
}

void write_summary(const std::string& directory, const nlohmann::json& summary) {
  write_file_atomically(directory + "/summary.json", summary.dump(2) + "\n");
  const RunSummary parsed = parse_run_summary(summary);
  for (const std::string& warning : {model_range_warning(parsed), plate_throw_warning(parsed)})
    if (!warning.empty()) std::fprintf(stderr, "%s\n", warning.c_str());
}

}  // namespace shearbox::report
