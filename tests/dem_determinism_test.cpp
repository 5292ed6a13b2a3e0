// Determinism of the DEM engine: two identical runs, and 1 vs 2 threads on a scene large enough
// for the parallel loops to run in parallel, give the same hash of the final state; a pinned hash
// of Table 1 after a short direct shear at 1, 2 and 3 threads (as Box2D's test_determinism.c);
// and the similarity rules (lengths x4, times x2, ...) give bit-identical dimensionless
// trajectories.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "dem_test_worlds.h"
#include "protocol/direct_shear_setup.h"
#include "scene/scene_parser.h"

namespace shearbox::dem {
namespace {

// 10 x 10 x 6 = 600 flat square clumps of four spheres (2400 spheres) of D = 1 cm, stacked so
// that their spheres form a simple cubic lattice compressed by 0.1 % of D (every neighbour
// touches: ~7000 contacts, so every loop of the step, pairs included, is longer than the engine's
// parallel minimum of 512), with random velocities and spins, in a box, under gravity, mu = 0.5,
// e = 0.5.
protocol::WorldDefinition large_clump_box() { return testing::clump_lattice_box(10, 6); }

struct RunResult {
  std::uint64_t hash = 0;
  std::int64_t contacts = 0;
  std::int64_t pair_slots = 0;
  int threads = 0;
};

RunResult run_large(const protocol::WorldDefinition& world, int threads) {
  scene::DemNumerics n = testing::numerics();
  n.time_step_fraction = 0.5;
  n.threads = threads;
  DemEngine engine(world, n);
  engine.step(200);
  return {testing::state_hash(engine), engine.contact_statistics().contact_count,
          static_cast<std::int64_t>(engine.data().pairs.size()), engine.thread_count()};
}

// Bit-for-bit: the same hash, no tolerance (every slot writes only itself and bodies gather in a
// fixed order, so the thread count must not change a bit).
TEST(DemDeterminism, SameHashForTwoRunsAndForOneAndTwoThreads) {
  const protocol::WorldDefinition world = large_clump_box();
  const RunResult first = run_large(world, 1);
  const RunResult second = run_large(world, 1);
  const RunResult parallel = run_large(world, 2);
  std::printf("[determinism] %zu clumps, 200 steps: %lld contacts, %lld pair slots at the end; hashes %016llx, "
              "%016llx (1 thread), %016llx (%d threads)\n",
              world.bodies.size(), static_cast<long long>(first.contacts), static_cast<long long>(first.pair_slots),
              static_cast<unsigned long long>(first.hash), static_cast<unsigned long long>(second.hash),
              static_cast<unsigned long long>(parallel.hash), parallel.threads);
  EXPECT_EQ(parallel.threads, 2);
  EXPECT_GT(first.contacts, 512) << "the contact loops must be long enough to run in parallel";
  EXPECT_GT(first.pair_slots, 512);
  EXPECT_EQ(first.hash, second.hash);
  EXPECT_EQ(first.hash, parallel.hash);
}

// ---- The step hook ----

// A hook that throws at its third call: the exception must come out of step() as thrown, on one
// thread or two (an exception leaving an OpenMP region calls std::terminate), the engine stopped
// after the step under way.
class ThrowingHook final : public protocol::StepHook {
 public:
  bool after_step(protocol::Engine&) override {
    if (++calls == 3) throw std::runtime_error("the hook's failure");
    return true;
  }
  int calls = 0;
};

TEST(DemStepHook, WhatTheHookThrowsComesOutOfStepOnOneAndTwoThreads) {
  const protocol::WorldDefinition world = large_clump_box();
  for (const int threads : {1, 2}) {
    scene::DemNumerics n = testing::numerics();
    n.threads = threads;
    DemEngine engine(world, n);
    ThrowingHook hook;
    try {
      engine.step(10, &hook);
      ADD_FAILURE() << "step did not throw";
    } catch (const std::runtime_error& error) {
      EXPECT_STREQ(error.what(), "the hook's failure");
    }
    EXPECT_EQ(hook.calls, 3);
    EXPECT_EQ(engine.steps_taken(), 3) << threads << " threads";
  }
}

// ---- Pinned hash: Table 1, a short direct shear ----

// Keeps nothing: the test hashes the final state.
class NoObserver final : public protocol::RunObserver {
 public:
  void record(const protocol::Engine&) override {}
  void progress(const std::string&, double, const protocol::Engine&) override {}
  void series(const protocol::ShearSeriesRecord&) override {}
};

// Table 1's 993 clumps (1986 spheres, several thousand contacts: every parallel loop runs in
// parallel, unlike the quick scene's 155) through the three stages, each cut short: growth
// 0.02 s + 0.01 s settling, loading 0.01-0.02 s, shear 0.2 mm. The hash of the bodies' final state
// is pinned: it must not change with the thread count, nor unannounced with any change to the
// code. A change of physics or of the order of floating-point operations changes it; such a
// change says so in its commit and pins the new value (printed below).
constexpr std::uint64_t kTable1ShortShearHash = 0x1715e5c097639524ULL;

struct Table1Run {
  std::uint64_t hash = 0;
  std::int64_t contacts = 0;
  int threads = 0;
};

Table1Run run_table1_short_shear(int threads) {
  const scene::SceneSpec scene = scene::load_scene(
      SHEARBOX_SOURCE_DIR "/scenes/table1.json",
      {{"/protocol/growth/duration", "0.02"}, {"/protocol/growth/settle_time", "0.01"},
       {"/protocol/loading/min_duration", "0.01"}, {"/protocol/loading/max_duration", "0.02"},
       {"/protocol/shear_displacement", "2e-4"}, {"/protocol/average_window", "[0.5e-4, 1.5e-4]"}});
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
  scene::DemNumerics numerics = scene.numerics.dem;
  numerics.threads = threads;
  DemEngine engine(world.built, numerics);
  const protocol::DirectShearOptions options = protocol::prepare_engine(engine, world, scene);
  NoObserver observer;
  protocol::run_direct_shear(engine, world.built, world.walls, scene, options, observer);
  return {testing::state_hash(engine), engine.contact_statistics().contact_count, engine.thread_count()};
}

TEST(DemDeterminism, Table1ShortShearHasThePinnedHashAtOneTwoAndThreeThreads) {
  for (const int threads : {1, 2, 3}) {
    const Table1Run run = run_table1_short_shear(threads);
    std::printf("[determinism] Table 1, short shear, %d threads: %lld contacts, hash 0x%016llxULL\n", run.threads,
                static_cast<long long>(run.contacts), static_cast<unsigned long long>(run.hash));
    EXPECT_EQ(run.threads, threads);
    EXPECT_GT(run.contacts, 512) << "the contact loops must be long enough to run in parallel";
    EXPECT_EQ(run.hash, kTable1ShortShearHash) << threads << " threads";
  }
}

// ---- 12. Similarity ----

// The similarity rules: lengths x L, times x T, velocities x L/T, masses x L^3 (same density),
// stresses and E x (L/T)^2 (rho v^2), gravity x L/T^2. With L = 4, T = 2: velocities x2, angular
// velocities x1/2, masses x64, moments x4^5, E x4, gravity x1. All factors are
// powers of two, so every product in the engine scales exactly and the dimensionless trajectories
// must be bit-identical when the time step is a fraction of the critical one (which scales by T).
constexpr double kLength = 4.0;
constexpr double kTime = 2.0;

protocol::WorldDefinition scaled(protocol::WorldDefinition world) {
  const double velocity = kLength / kTime;
  world.gravity *= kLength / (kTime * kTime);
  for (auto& m : world.materials) m.youngs_modulus *= (kLength / kTime) * (kLength / kTime);
  for (auto& b : world.bodies) {
    b.scale *= kLength;  // exact: a power of two
    b.mass *= kLength * kLength * kLength;
    b.principal_moments *= kLength * kLength * kLength * kLength * kLength;
    b.position *= kLength;
    b.velocity *= velocity;
    b.angular_velocity /= kTime;
  }
  for (auto& w : world.walls) {
    w.point *= kLength;
    w.velocity *= velocity;
  }
  return world;
}

// 18 clumps (pairs and triplets) and 9 spheres thrown into a box with a moving lid, under a
// gravity of 5 g (so that they pile up within the run), mu = 0.4, e = 0.6, for 1000 steps at
// 0.5 of the critical step.
protocol::WorldDefinition small_scene() {
  const double size = 0.01;
  protocol::WorldDefinition world;
  world.gravity = {0.0, 0.0, -5.0 * 9.81};
  world.materials = {testing::elastic_material(5.0e6), testing::rigid_material()};
  world.interactions = {testing::interaction(0, 0, 0.4, 0.6), testing::interaction(0, 1, 0.4, 0.6)};
  const std::vector<protocol::BodyDefinition> kinds = {
      testing::clump(clump::pair_template(0.3), size, 2500.0, 0, Eigen::Vector3d::Zero(),
                     Eigen::Quaterniond::Identity(), scene::MassPropertiesMethod::exact),
      testing::clump(testing::asymmetric_triplet_template(), size, 2500.0, 0, Eigen::Vector3d::Zero()),
      testing::sphere(0.5 * size, 2500.0, 0, Eigen::Vector3d::Zero())};
  testing::LatticeOptions lattice;
  lattice.nx = lattice.ny = lattice.nz = 3;
  lattice.spacing = 1.75 * size;
  lattice.low = Eigen::Vector3d::Constant(0.9 * size);
  lattice.jitter = 0.05 * size;
  lattice.speed = 1.0;
  lattice.spin = 10.0;
  lattice.seed = 5;
  testing::add_lattice(world.bodies, kinds, lattice);
  testing::add_box(world.walls, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(5.6 * size), 1);
  world.walls[5].velocity = {0.0, 0.0, -0.05};  // the lid (z high) moves down
  return world;
}

TEST(DemSimilarity, ScaledSceneGivesBitIdenticalDimensionlessTrajectories) {
  const protocol::WorldDefinition small = small_scene();
  scene::DemNumerics n = testing::numerics();
  n.time_step_fraction = 0.5;
  DemEngine reference(small, n);
  DemEngine big(scaled(small), n);
  EXPECT_EQ(big.time_step(), kTime * reference.time_step());
  std::int64_t first_mismatch = -1;
  std::int64_t most_contacts = 0;
  for (std::int64_t step = 1; step <= 1000; ++step) {
    reference.step(1);
    big.step(1);
    most_contacts = std::max(most_contacts, reference.contact_statistics().contact_count);
    const auto r = reference.bodies();
    const auto s = big.bodies();
    for (std::size_t b = 0; b < r.position.size() && first_mismatch < 0; ++b) {
      const bool same = s.position[b] / kLength == r.position[b] &&
                        s.velocity[b] / (kLength / kTime) == r.velocity[b] &&
                        s.angular_velocity[b] * kTime == r.angular_velocity[b] &&
                        s.orientation[b].coeffs() == r.orientation[b].coeffs();
      if (!same) {
        first_mismatch = step;
        ADD_FAILURE() << "step " << step << ", body " << b << ": position/4 - reference "
                      << (s.position[b] / kLength - r.position[b]).transpose() << ", velocity/2 - reference "
                      << (s.velocity[b] / (kLength / kTime) - r.velocity[b]).transpose();
      }
    }
    if (first_mismatch >= 0) break;
  }
  std::printf("[similarity] time steps %.6e s and %.6e s\n", reference.time_step(), big.time_step());
  std::printf("[similarity] %zu bodies, 1000 steps, up to %lld contacts: %s\n", small.bodies.size(),
              static_cast<long long>(most_contacts),
              first_mismatch < 0 ? "bit-identical" : "mismatch (see the failure)");
  EXPECT_GT(most_contacts, 20) << "the scene must have contacts for the comparison to mean something";
}

}  // namespace
}  // namespace shearbox::dem
