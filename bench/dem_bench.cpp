// DEM engine throughput (issue: "fast from the start"). Prints sphere-steps per second.
//
// SettledPour: scenes/pour.json (993 Table 1 pair clumps, 25 % overlap, in a 10 x 10 cm box of
// walls; Hertz-Mindlin with history, E = 58 MPa, nu = 0.3, mu = 0.8, e = 0.7, dt = 1e-5 s) is
// poured and settled once per process (0.5 s simulated), then each iteration runs 10,000 steps
// from the settled state on 1 or 2 threads.
// FeatureCost: the same number of single spheres, alone and with one clump added, so the clump
// path's cost (rotation, sphere placement) shows as the difference per sphere-step.
// BulletSettledPour: the DEM's settled pour handed to the Bullet backend (same bodies, poses at
// rest), 200 steps of dt = 1e-4 s per iteration: milliseconds per step for rigid and soft
// contacts at 20 and 200 solver iterations (one thread: Debian's Bullet is not multithreaded).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "bullet/bullet_engine.h"
#include "pour_world.h"
#include "dem/dem_engine.h"
#include "protocol/world_builder.h"
#include "scene/scene_parser.h"

namespace {

using shearbox::bench::pour_world;
using shearbox::dem::DemEngine;

constexpr std::int64_t kMeasuredSteps = 10'000;

// The settled pour, made once, and the world it came from.
const shearbox::protocol::WorldDefinition& pour_built() {
  static const shearbox::protocol::WorldDefinition built =
      pour_world(shearbox::scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/pour.json"));
  return built;
}

const DemEngine& settled_pour() {
  static const std::unique_ptr<DemEngine> engine = [] {
    const auto scene = shearbox::scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/pour.json");
    auto settled = std::make_unique<DemEngine>(pour_built(), scene.numerics.dem);
    settled->step(std::llround(scene.protocol.duration / settled->time_step()));
    std::fprintf(stderr, "settled pour: %lld spheres, %lld contacts, max overlap %.3f of the radius\n",
                 static_cast<long long>(settled->sphere_count()),
                 static_cast<long long>(settled->contact_statistics().contact_count),
                 settled->contact_statistics().max_overlap_ratio);
    return settled;
  }();
  return *engine;
}

void report(benchmark::State& state, const DemEngine& engine, std::int64_t steps_per_iteration) {
  state.counters["sphere_steps_per_s"] = benchmark::Counter(
      static_cast<double>(engine.sphere_count() * steps_per_iteration), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["spheres"] = static_cast<double>(engine.sphere_count());
  state.counters["contacts"] = static_cast<double>(engine.contact_statistics().contact_count);
  state.counters["candidates"] = static_cast<double>(engine.data().pairs.size() + engine.data().wall_contacts.size());
}

void SettledPour(benchmark::State& state) {
  const DemEngine& settled = settled_pour();
  for (auto _ : state) {
    state.PauseTiming();
    DemEngine engine = settled;
    engine.set_threads(static_cast<int>(state.range(0)));
    state.ResumeTiming();
    engine.step(kMeasuredSteps);
    benchmark::DoNotOptimize(engine.data().position.data());
  }
  report(state, settled, kMeasuredSteps);
}
BENCHMARK(SettledPour)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

// Single spheres settled in the pour box; with_clump adds one pair clump on top.
void FeatureCost(benchmark::State& state) {
  const bool with_clump = state.range(0) != 0;
  auto scene = shearbox::scene::load_scene(
      SHEARBOX_SOURCE_DIR "/scenes/pour.json",
      {{"/particles/template", "\"sphere\""}, {"/particles/count", "1986"}, {"/protocol/duration", "0.3"}});
  auto built = pour_world(scene);
  if (with_clump) {
    shearbox::scene::Body clump;
    clump.shape = shearbox::scene::BodyShape::clump;
    clump.template_name = "pair25";
    clump.diameter = 7.31e-3;
    clump.material = "particle";
    clump.position = {0.0, 0.0, 0.5};
    shearbox::protocol::add_bodies(scene, {clump}, built);
  }
  DemEngine engine(built, scene.numerics.dem);
  engine.set_threads(1);
  engine.step(std::llround(scene.protocol.duration / engine.time_step()));  // settle
  constexpr std::int64_t steps = 2000;
  for (auto _ : state) engine.step(steps);
  state.counters["clump_path"] = engine.model().features.clumps ? 1.0 : 0.0;
  report(state, engine, steps);
}
BENCHMARK(FeatureCost)->Arg(0)->Arg(1)->ArgName("with_clump")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BulletSettledPour(benchmark::State& state) {
  const DemEngine& settled = settled_pour();
  shearbox::protocol::WorldDefinition world = pour_built();
  const shearbox::protocol::BodyStateView at_rest = settled.bodies();
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    world.bodies[b].position = at_rest.position[b];
    world.bodies[b].orientation = at_rest.orientation[b];
    world.bodies[b].velocity = at_rest.velocity[b];
    world.bodies[b].angular_velocity = at_rest.angular_velocity[b];
  }
  shearbox::scene::BulletNumerics numerics;
  numerics.contact = state.range(0) != 0 ? shearbox::scene::BulletContact::soft : shearbox::scene::BulletContact::rigid;
  numerics.solver_iterations = static_cast<int>(state.range(1));
  shearbox::bullet::BulletEngine engine(world, numerics);
  engine.step(50);  // the contact manifolds and warm starting in place
  constexpr std::int64_t steps = 200;
  for (auto _ : state) engine.step(steps);
  state.counters["ms_per_step"] =
      benchmark::Counter(static_cast<double>(steps) * 1e-3, benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
  state.counters["sphere_steps_per_s"] = benchmark::Counter(static_cast<double>(engine.sphere_count() * steps),
                                                            benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = static_cast<double>(engine.contact_statistics().contact_count);
  state.counters["manifolds"] = static_cast<double>(engine.manifold_count());
}
BENCHMARK(BulletSettledPour)
    ->Args({0, 20})
    ->Args({1, 20})
    ->Args({1, 200})
    ->ArgNames({"soft", "iterations"})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
