#include "report/run_summary.h"

#include "report/atomic_file.h"
#include "scene/scene_parser.h"

namespace shearbox::report {
namespace {

nlohmann::json energy_json(const protocol::MechanicalEnergy& e) {
  return {{"translational", e.translational}, {"rotational", e.rotational}, {"potential", e.potential},
          {"elastic", e.elastic},             {"total", e.total()}};
}

}  // namespace

nlohmann::json free_run_summary(const protocol::FreeRunResult& result, const protocol::Engine& engine,
                                const scene::SceneSpec& scene) {
  const protocol::EngineInfo info = engine.info();
  const double steps = static_cast<double>(result.steps);
  const double bodies = static_cast<double>(engine.bodies().position.size());
  const double per_second = result.wall_time_s > 0.0 ? 1.0 / result.wall_time_s : 0.0;
  nlohmann::json summary;
  summary["backend"] = engine.backend_name();
  summary["protocol"] = "free";
  summary["steps"] = result.steps;
  summary["time_step"] = engine.time_step();
  summary["time_step_limit"] = info.time_step_limit;
  summary["rayleigh_time_step"] = info.rayleigh_time_step;
  summary["simulated_time"] = engine.time();
  summary["threads"] = info.threads;
  summary["bodies"] = static_cast<std::int64_t>(bodies);
  summary["spheres"] = engine.sphere_count();
  summary["wall_time_s"] = result.wall_time_s;
  summary["sphere_steps_per_s"] = static_cast<double>(engine.sphere_count()) * steps * per_second;
  summary["body_steps_per_s"] = bodies * steps * per_second;
  summary["neighbour_rebuilds"] = info.neighbour_rebuilds;
  summary["max_overlap_ratio"] = result.max_overlap_ratio;
  summary["max_overlap_ratio_p99"] = result.overlap_ratio_p99;
  // Without moving walls or external forces the loss is what damping and friction dissipated.
  summary["energy"] = {{"initial", energy_json(result.energy_initial)},
                       {"final", energy_json(result.energy_final)},
                       {"loss", result.energy_initial.total() - result.energy_final.total()}};
  summary["provenance"] = {{"version", SHEARBOX_VERSION},
                           {"git_commit", SHEARBOX_GIT_COMMIT},
                           {"scene_hash", scene::scene_hash(scene)}};
  return summary;
}

void write_summary(const std::string& directory, const nlohmann::json& summary) {
  write_file_atomically(directory + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace shearbox::report
