// The DEM engine's memory layout (src/dem/spatial_order.h): bodies are stored along a Morton curve
// of the neighbour cells, laid out afresh at every rebuild, while everything the engine shows is
// in input order (the state blob too), and a restored state lays out the same order. (That the layout leaves the
// trajectory bit for bit that of the input order is DemDeterminism's pinned hash, which predates
// the layout, and DemNeighbourList.ForcesDoNotDependOnTheSkin, whose two engines lay out apart.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>

#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

constexpr double kSize = 0.01;  // m: the clumps' D, the spheres' mean diameter

// 10 x 10 x 4 bodies, spheres and pair clumps in turn, on a lattice of 1.7 D in a box under
// gravity, mu = 0.5 (springs to carry), with random velocities, numbered in a shuffled order (a
// pour's insertion order says nothing of where a body ends up).
protocol::WorldDefinition shuffled_lattice() {
  protocol::WorldDefinition world;
  world.gravity = {0.0, 0.0, -9.81};
  world.materials = {testing::elastic_material(1.0e7), testing::rigid_material()};
  world.interactions = {testing::interaction(0, 0, 0.5, 0.5), testing::interaction(0, 1, 0.5, 0.5)};
  const std::vector<protocol::BodyDefinition> kinds = {
      testing::sphere(0.5 * kSize, 2500.0, 0, Eigen::Vector3d::Zero()),
      testing::clump(clump::pair_template(0.4), kSize, 2500.0, 0, Eigen::Vector3d::Zero(),
                     Eigen::Quaterniond::Identity(), scene::MassPropertiesMethod::exact)};
  testing::LatticeOptions lattice;
  lattice.nx = lattice.ny = 10;
  lattice.nz = 4;
  lattice.spacing = 1.7 * kSize;
  lattice.low = Eigen::Vector3d::Constant(kSize);
  lattice.speed = 0.2;
  lattice.spin = 10.0;
  lattice.seed = 7;
  testing::add_lattice(world.bodies, kinds, lattice);
  std::mt19937_64 random(11);
  std::shuffle(world.bodies.begin(), world.bodies.end(), random);
  testing::add_box(world.walls, Eigen::Vector3d::Zero(), {18.0 * kSize, 18.0 * kSize, 10.0 * kSize}, 1);
  return world;
}

// Sum of the distances between bodies adjacent in `order` (body positions in input order).
double path_length(const protocol::WorldDefinition& world, const std::vector<std::int32_t>& order) {
  double length = 0.0;
  for (std::size_t i = 1; i < order.size(); ++i)
    length += (world.bodies[static_cast<std::size_t>(order[i])].position -
               world.bodies[static_cast<std::size_t>(order[i - 1])].position)
                  .norm();
  return length;
}

// At construction: the slots follow the curve (adjacent slots are near in space: the path through
// the slots is under a third of the path through the shuffled input order; on the curve it is
// about one lattice pitch a step), while bodies(), the spheres and the state blob's positions are
// in input order, exactly the positions given.
TEST(DemLayout, StoresBodiesAlongTheCurveAndShowsThemInInputOrder) {
  const protocol::WorldDefinition world = shuffled_lattice();
  const DemEngine engine(world, testing::numerics());
  const DemData& data = engine.data();
  std::vector<std::int32_t> input_order(world.bodies.size());
  std::iota(input_order.begin(), input_order.end(), 0);
  const double along_slots = path_length(world, data.body_id);
  const double along_input = path_length(world, input_order);
  std::printf("[layout] %zu bodies: path through the slots %.3f m, through the input order %.3f m\n",
              world.bodies.size(), along_slots, along_input);
  EXPECT_LT(along_slots, along_input / 3.0);

  const protocol::BodyStateView view = engine.bodies();
  const scene::EngineState state = engine.save_state();
  const auto saved = std::find_if(state.reals.begin(), state.reals.end(), [](const auto& a) { return a.name == "position"; });
  ASSERT_NE(saved, state.reals.end());
  ASSERT_EQ(saved->values.size(), 3 * world.bodies.size());
  ASSERT_EQ(view.position.size(), world.bodies.size());
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    ASSERT_EQ(view.position[b], world.bodies[b].position) << "body " << b;
    ASSERT_EQ(view.velocity[b], world.bodies[b].velocity) << "body " << b;
    ASSERT_EQ(saved->values[3 * b + 2], world.bodies[b].position.z()) << "body " << b;
    ASSERT_EQ(data.body_id[static_cast<std::size_t>(data.body_slot[b])], static_cast<std::int32_t>(b));
  }
  std::vector<protocol::SphereView> spheres;
  engine.collect_spheres(spheres);
  std::size_t s = 0;
  for (std::size_t b = 0; b < world.bodies.size(); ++b)
    for (std::size_t k = 0; k < world.bodies[b].sphere_count(); ++k, ++s) {
      ASSERT_EQ(spheres[s].body, static_cast<std::int32_t>(b)) << "sphere " << s;
      ASSERT_EQ(spheres[s].radius, world.bodies[b].sphere_radius(k)) << "sphere " << s;
    }
  EXPECT_EQ(s, spheres.size());
}

// A run saved mid-fall (after rebuilds that moved bodies between slots) and restored into a fresh
// engine: the same layout, the same blob saved again (it is in input order, whatever the layout)
// and, 300 steps on, the same state bit for bit.
TEST(DemLayout, ARestoredStateLaysOutTheSameOrderAndContinuesBitForBit) {
  const protocol::WorldDefinition world = shuffled_lattice();
  DemEngine run(world, testing::numerics());
  const std::vector<std::int32_t> first_layout = run.data().body_id;
  run.step(4000);
  ASSERT_GT(run.data().neighbour_builds, 3) << "the bodies must move enough to rebuild";
  ASSERT_NE(run.data().body_id, first_layout) << "the rebuilds must have moved bodies between slots";
  ASSERT_GT(run.contact_statistics().contact_count, 100) << "springs must be in the state";
  DemEngine restored(world, testing::numerics());
  const scene::EngineState saved = run.save_state();
  restored.restore_state(saved);
  EXPECT_EQ(restored.data().body_id, run.data().body_id);
  EXPECT_TRUE(restored.save_state() == saved);
  EXPECT_EQ(testing::state_hash(restored), testing::state_hash(run));
  run.step(300);
  restored.step(300);
  EXPECT_EQ(testing::state_hash(restored), testing::state_hash(run));
  EXPECT_EQ(restored.data().neighbour_builds, run.data().neighbour_builds);
}

// A fault names the body by its input index: the body pushed to run away sits in another slot of
// the layout, and the step's faults name it (and only it: it is not the first body of any order
// but the input one's).
TEST(DemLayout, AFaultNamesTheBodyByItsInputIndex) {
  const protocol::WorldDefinition world = shuffled_lattice();
  DemEngine engine(world, testing::numerics());
  const DemData& data = engine.data();
  // The input body in the last slot, if it is not its own slot; else the first that is not.
  std::int32_t pushed = data.body_id.back();
  for (std::size_t slot = data.body_id.size(); slot-- > 0 && data.body_slot[static_cast<std::size_t>(pushed)] ==
                                                                 static_cast<std::int32_t>(pushed);)
    pushed = data.body_id[slot];
  ASSERT_NE(data.body_slot[static_cast<std::size_t>(pushed)], pushed) << "the layout must move the body";
  ASSERT_GT(pushed, 0) << "a fault of body 0 would also be the first in slot order";
  // Over a step of dt, F dt^2 / m = 1000 smallest radii: a runaway in the first kick.
  const auto body = static_cast<std::size_t>(pushed);
  const double radius = world.bodies[body].smallest_sphere_radius();
  const double dt = engine.time_step();
  engine.set_external_force(pushed, Eigen::Vector3d(1000.0 * radius * world.bodies[body].mass / (dt * dt), 0.0, 0.0));
  const protocol::StepFaults faults = engine.step(3);
  EXPECT_TRUE(faults.runaway);
  EXPECT_EQ(faults.step, 0);
  EXPECT_EQ(faults.body, pushed);
  EXPECT_NE(faults.message.find("body " + std::to_string(pushed) + " "), std::string::npos) << faults.message;
}

// What bodies() shows a hook that asks every step (the protocol's does; the kick then copies the
// bodies into input order in parallel) is the step's state, body by body, through every rebuild
// of the layout: compared with the engine's slots read through the layout maps.
TEST(DemLayout, AHookAskingEveryStepSeesTheBodiesOfThatStep) {
  struct Compare final : protocol::StepHook {
    std::int64_t mismatches = 0;
    std::int64_t checks = 0;
    bool after_step(protocol::Engine& engine) override {
      const auto& dem = static_cast<const DemEngine&>(engine);
      const protocol::BodyStateView view = dem.bodies();
      const DemData& data = dem.data();
      for (std::size_t b = 0; b < view.position.size(); ++b) {
        const auto slot = static_cast<std::size_t>(data.body_slot[b]);
        mismatches += view.position[b] != data.position[slot] || view.velocity[b] != data.velocity[slot] ||
                      view.angular_velocity[b] != data.angular_velocity[slot] ||
                      !view.orientation[b].coeffs().cwiseEqual(data.orientation[slot].coeffs()).all();
        ++checks;
      }
      return true;
    }
  };
  DemEngine engine(shuffled_lattice(), testing::numerics());
  const std::int64_t builds = engine.data().neighbour_builds;
  Compare compare;
  engine.step(2000, &compare);
  EXPECT_GT(engine.data().neighbour_builds, builds + 1) << "the layout must change under the hook";
  EXPECT_EQ(compare.checks, 2000 * static_cast<std::int64_t>(engine.data().body_id.size()));
  EXPECT_EQ(compare.mismatches, 0);
}

}  // namespace
}  // namespace shearbox::dem
