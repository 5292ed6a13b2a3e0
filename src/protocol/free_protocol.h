// The `free` protocol: the scene's bodies, walls and inserted particles left to move for
// protocol.duration, recorded every output.interval.
#pragma once

#include <cstdint>

#include "core/engine.h"
#include "protocol/measurements.h"
#include "protocol/run_observer.h"
#include "scene/scene_spec.h"

namespace shearbox::protocol {

struct FreeRunResult {
  std::int64_t steps = 0;
  double wall_time_s = 0.0;
  double max_overlap_ratio = 0.0;       // largest seen at any step
  double overlap_ratio_p99 = 0.0;       // 99th percentile over the contacts at the records
  MechanicalEnergy energy_initial;
  MechanicalEnergy energy_final;
  bool interrupted = false;  // stopped by RunObserver::stop_requested
};

// Steps between records: output.interval / dt rounded (at least 1), or 100 when interval is 0.
std::int64_t steps_between_records(double interval, double time_step);

FreeRunResult run_free(Engine& engine, const WorldDefinition& world, const scene::SceneSpec& scene,
                       RunObserver& observer);

}  // namespace shearbox::protocol
