#include "protocol/free_protocol.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace shearbox::protocol {

std::int64_t steps_between_records(double interval, double time_step) {
  if (interval <= 0.0) return 100;
  return std::max<std::int64_t>(1, std::llround(interval / time_step));
}

namespace {

// Keeps the largest overlap of any step; stops on request.
class LargestOverlap final : public StepHook {
 public:
  explicit LargestOverlap(const RunObserver& observer) : observer_(observer) {}
  bool after_step(Engine& engine) override {
    largest = std::max(largest, engine.contact_statistics().max_overlap_ratio);
    interrupted = observer_.stop_requested();
    return !interrupted;
  }
  double largest = 0.0;
  bool interrupted = false;

 private:
  const RunObserver& observer_;
};

}  // namespace

FreeRunResult run_free(Engine& engine, const WorldDefinition& world, const scene::SceneSpec& scene,
                       RunObserver& observer) {
  FreeRunResult result;
  const std::int64_t total_steps = std::llround(scene.protocol.duration / engine.time_step());
  const std::int64_t record_every = steps_between_records(scene.output.interval, engine.time_step());
  OverlapStatistics overlaps;
  result.energy_initial = mechanical_energy(engine, world);
  observer.record(engine);
  const auto start = std::chrono::steady_clock::now();
  LargestOverlap largest(observer);
  for (std::int64_t n = 0; n < total_steps && !largest.interrupted;) {
    const std::int64_t before = engine.steps_taken();
    throw_if_faulted(engine.step(std::min(record_every, total_steps - n), &largest));
    n += engine.steps_taken() - before;
    overlaps.sample(engine);
    observer.record(engine);
    observer.progress("free", static_cast<double>(n) / static_cast<double>(total_steps), engine);
  }
  result.max_overlap_ratio = largest.largest;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.steps = engine.steps_taken();
  result.interrupted = largest.interrupted;
  result.overlap_ratio_p99 = overlaps.percentile(0.99);
  result.energy_final = mechanical_energy(engine, world);
  return result;
}

}  // namespace shearbox::protocol
