#include "protocol/step_counts.h"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "scene/scene_error.h"

namespace shearbox::protocol {
namespace {

// The most steps one duration may ask for: int64's range, where std::llround stops being defined.
constexpr double kMaxSteps = 9.2e18;

struct Duration {
  const char* pointer;
  double seconds;
  bool needs_a_step;  // the stage is empty without one (a zero settle time or ramp is allowed)
  bool adds_to_run;   // part of the longest the run can last (the loading ramp and minimum are in its maximum)
};

}  // namespace

void check_step_counts(const scene::SceneSpec& scene, double time_step) {
  if (scene.protocol.type != scene::ProtocolType::direct_shear) return;
  const scene::Protocol& protocol = scene.protocol;
  const bool pour = protocol.packing == scene::PackingMethod::pour;
  const std::vector<Duration> durations{
      {pour ? "/protocol/pour/duration" : "/protocol/growth/duration",
       pour ? protocol.pour.duration : protocol.growth.duration, false, true},  // at least one step anyway
      {"/protocol/growth/settle_time", protocol.growth.settle_time, false, true},
      {"/protocol/loading/ramp_duration", protocol.loading.ramp_duration, false, false},
      {"/protocol/loading/min_duration", protocol.loading.min_duration, false, false},
      {"/protocol/loading/max_duration", protocol.loading.max_duration, true, true},
      // The shear takes S / (U dt) steps.
      {"/protocol/shear_displacement", protocol.shear_displacement / protocol.shear_velocity, true, true}};
  std::vector<scene::SceneIssue> issues;
  double run_seconds = 0.0;  // the longest the run can last
  for (const Duration& duration : durations) {
    const double steps = duration.seconds / time_step;
    if (!(steps <= kMaxSteps))
      issues.push_back({duration.pointer, fmt::format("needs {:.3g} steps of {:.3g} s, more than a run can count "
                                                      "({:.3g}): the time step or this value is extreme",
                                                      steps, time_step, kMaxSteps)});
    else if (duration.needs_a_step && std::llround(steps) < 1)
      issues.push_back({duration.pointer, fmt::format("lasts {:.3g} steps of {:.3g} s, which rounds to none: the "
                                                      "stage would be empty",
                                                      steps, time_step)});
    if (duration.adds_to_run) run_seconds += duration.seconds;
  }
  const double interval = scene.output.interval;
  if (interval / time_step > kMaxSteps)
    issues.push_back({"/output/interval", fmt::format("is {:.3g} steps of {:.3g} s, more than a run can count",
                                                      interval / time_step, time_step)});
  else if (interval > run_seconds)
    issues.push_back({"/output/interval", fmt::format("{:.6g} s is longer than the whole run ({:.6g} s at most): no "
                                                      "row would be written",
                                                      interval, run_seconds)});
  if (!issues.empty()) throw scene::SceneError(issues);
}

}  // namespace shearbox::protocol
