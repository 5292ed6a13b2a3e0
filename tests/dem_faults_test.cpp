// A DEM step's faults come back as data (core/engine.h StepFaults): the engine stops after the
// step that found one, names the step and the body, and does not throw; the protocol's
// throw_if_faulted turns them into a NumericalFailure.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

constexpr double kRadius = 0.005;  // m

protocol::WorldDefinition two_spheres(const Eigen::Vector3d& second, const Eigen::Vector3d& first_velocity) {
  protocol::WorldDefinition world;
  world.gravity = Eigen::Vector3d::Zero();
  world.materials = {testing::elastic_material()};
  world.interactions = {testing::interaction(0, 0, 0.0, 0.5)};
  world.bodies = {testing::sphere(kRadius, 2500.0, 0, Eigen::Vector3d::Zero(), first_velocity),
                  testing::sphere(kRadius, 2500.0, 0, second)};
  return world;
}

// A body crossing more than its radius in one step: a runaway of body 0 at the first step, the
// call stops there (1 step of 10), and the protocol's check throws with the same message.
TEST(DemStepFaults, ARunawayBodyIsReturnedNamingTheStepAndTheBody) {
  DemEngine probe(two_spheres({0.1, 0.0, 0.0}, Eigen::Vector3d::Zero()), testing::numerics());
  const double fast = 2.0 * kRadius / probe.time_step();  // two radii a step
  DemEngine engine(two_spheres({0.1, 0.0, 0.0}, {0.0, 0.0, fast}), testing::numerics());
  protocol::StepFaults faults;
  ASSERT_NO_THROW(faults = engine.step(10));
  EXPECT_TRUE(faults.runaway);
  EXPECT_FALSE(faults.non_finite);
  EXPECT_FALSE(faults.overlap_beyond_bound);
  EXPECT_EQ(faults.body, 0);
  EXPECT_EQ(faults.step, 0);
  EXPECT_EQ(engine.steps_taken(), 1) << "the call must stop after the step that faulted";
  EXPECT_NE(faults.message.find("numerical failure at step 0: body 0"), std::string::npos) << faults.message;
  EXPECT_THROW(protocol::throw_if_faulted(faults), protocol::NumericalFailure);
  EXPECT_NO_THROW(protocol::throw_if_faulted(protocol::StepFaults{}));
}

TEST(DemStepFaults, ANonFiniteVelocityIsNotARunaway) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DemEngine engine(two_spheres({0.1, 0.0, 0.0}, {nan, 0.0, 0.0}), testing::numerics());
  const protocol::StepFaults faults = engine.step(5);
  EXPECT_TRUE(faults.non_finite);
  EXPECT_FALSE(faults.runaway);
  EXPECT_EQ(faults.body, 0);
}

// Two spheres whose centres are 0.9 r apart overlap by 1.1 r: beyond the bound of one radius
// (a step of 0.1 us, so that one step barely separates them).
TEST(DemStepFaults, AnOverlapBeyondTheRadiusIsReturnedNamingTheContact) {
  DemEngine engine(two_spheres({0.9 * kRadius, 0.0, 0.0}, Eigen::Vector3d::Zero()), testing::numerics(1e-7));
  const protocol::StepFaults faults = engine.step(5);
  EXPECT_TRUE(faults.overlap_beyond_bound);
  EXPECT_FALSE(faults.runaway || faults.non_finite);
  EXPECT_EQ(engine.steps_taken(), 1);
  EXPECT_NE(faults.message.find("contact of sphere 0 (body 0) and sphere 1 (body 1)"), std::string::npos)
      << faults.message;
}

// A step without a fault returns none.
TEST(DemStepFaults, AQuietStepReturnsNoFault) {
  DemEngine engine(two_spheres({0.1, 0.0, 0.0}, {0.01, 0.0, 0.0}), testing::numerics());
  const protocol::StepFaults faults = engine.step(20);
  EXPECT_FALSE(faults.any());
  EXPECT_EQ(engine.steps_taken(), 20);
}

}  // namespace
}  // namespace shearbox::dem
