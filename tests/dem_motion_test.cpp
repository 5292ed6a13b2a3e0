// Translational motion of the DEM engine: free fall (exact for velocity Verlet), the weight of a
// settled pile on its floor, the critical time step (refused above, stable below, unstable
// above if it is a real limit), and the features a scene switches on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

using testing::relative_error;

// ---- 5. Free fall ----

// No contacts, constant gravity: velocity Verlet integrates a constant force exactly, so
// x_n = x0 + v0 t + g t^2 / 2 and v_n = v0 + g t at t = n dt, up to rounding. Tolerance 1e-12
// relative to the size of the terms (|x0| + |v0| t + |g| t^2 / 2): n roundings of ~1e-16 each
// after n <= 3000 steps stay below 1e-12.
void expect_exact_free_fall(double dt) {
  protocol::WorldDefinition world;
  world.gravity = {0.3, -0.2, -9.81};
  world.materials = {testing::elastic_material()};
  const Eigen::Vector3d x0(0.1, -0.2, 1.5);
  const Eigen::Vector3d v0(0.4, 0.1, 2.0);
  world.bodies = {testing::sphere(0.05, 2500.0, 0, x0, v0)};
  DemEngine engine(world, testing::numerics(dt));
  const auto steps = static_cast<std::int64_t>(std::llround(1.0 / dt));
  double worst_position = 0.0;
  double worst_velocity = 0.0;
  for (std::int64_t n = 1; n <= steps; ++n) {
    engine.step(1);
    const double t = static_cast<double>(n) * dt;
    const Eigen::Vector3d x = x0 + v0 * t + 0.5 * world.gravity * t * t;
    const Eigen::Vector3d v = v0 + world.gravity * t;
    const double position_scale = x0.norm() + v0.norm() * t + 0.5 * world.gravity.norm() * t * t;
    const double velocity_scale = v0.norm() + world.gravity.norm() * t;
    worst_position = std::max(worst_position, (engine.bodies().position[0] - x).norm() / position_scale);
    worst_velocity = std::max(worst_velocity, (engine.bodies().velocity[0] - v).norm() / velocity_scale);
  }
  std::printf("[free fall dt = %g s] %lld steps: worst relative error position %.2e, velocity %.2e\n", dt,
              static_cast<long long>(steps), worst_position, worst_velocity);
  EXPECT_LT(worst_position, 1e-12);
  EXPECT_LT(worst_velocity, 1e-12);
  EXPECT_DOUBLE_EQ(engine.time(), static_cast<double>(steps) * dt);
}

TEST(DemFreeFall, ExactAtAStepOfOneMillisecond) { expect_exact_free_fall(1.0e-3); }
TEST(DemFreeFall, ExactAtAStepOfThreeTenthsOfAMillisecond) { expect_exact_free_fall(3.3e-4); }

// ---- 6. A settled pile weighs its weight on the floor ----

// 36 spheres dropped into a box (floor z = 0, four side walls), e = 0.3 and mu = 0.5 between
// spheres and with the floor. The side walls are frictionless: a frictional wall would carry part
// of the weight (Janssen), and the check is that the floor carries all of it. wall_force is the
// force of the particles on the wall, so the floor's F_z is -weight. Tolerance 0.5 % (the
// issue's), once the kinetic energy is below 1e-8 of (weight x radius) (at 1e-9 the error measured 1e-6).
TEST(DemSettledPile, FloorCarriesTheWeight) {
  const double radius = 0.005;
  const double density = 2500.0;
  const double width = 7.0 * radius;
  protocol::WorldDefinition world;
  world.materials = {testing::elastic_material(1.0e7), testing::rigid_material("floor"),
                     testing::rigid_material("side")};
  world.interactions = {testing::interaction(0, 0, 0.5, 0.3), testing::interaction(0, 1, 0.5, 0.3),
                        testing::interaction(0, 2, 0.0, 0.3)};
  world.walls = {testing::plane_wall({0, 0, 0}, Eigen::Vector3d::UnitZ(), 1, "floor"),
                 testing::plane_wall({0, 0, 0}, Eigen::Vector3d::UnitX(), 2, "x-"),
                 testing::plane_wall({width, 0, 0}, -Eigen::Vector3d::UnitX(), 2, "x+"),
                 testing::plane_wall({0, 0, 0}, Eigen::Vector3d::UnitY(), 2, "y-"),
                 testing::plane_wall({0, width, 0}, -Eigen::Vector3d::UnitY(), 2, "y+")};
  clump::Random random(7);
  for (int layer = 0; layer < 4; ++layer)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d centre((1.1 + 2.3 * i + random.uniform(-0.1, 0.1)) * radius,
                                     (1.1 + 2.3 * j + random.uniform(-0.1, 0.1)) * radius, (1.2 + 2.3 * layer) * radius);
        world.bodies.push_back(testing::sphere(radius, density, 0, centre));
      }
  double weight = 0.0;
  for (const auto& body : world.bodies) weight += body.mass * -world.gravity.z();

  DemEngine engine(world, testing::numerics());
  const double quiet = 1e-8 * weight * radius;
  double energy = 0.0;
  while (engine.time() < 4.0) {
    engine.step(2000);
    energy = testing::kinetic_energy(engine);
    if (energy < quiet) break;
  }
  const Eigen::Vector3d floor = engine.wall_force(0);
  double side_z = 0.0;
  for (int w = 1; w < 5; ++w) side_z += engine.wall_force(w).z();
  const double error = relative_error(-floor.z(), weight);
  std::printf("[settled pile] after %.3f s (%lld steps of %.3g s), KE / (W r) = %.2e; floor F = (%.3e, %.3e, %.6e) N, "
              "weight %.6e N, err %.2e; side walls F_z %.1e N\n",
              engine.time(), static_cast<long long>(engine.steps_taken()), engine.time_step(), energy / (weight * radius),
              floor.x(), floor.y(), floor.z(), weight, error, side_z);
  EXPECT_LT(energy, quiet) << "the pile did not settle in 4 s";
  EXPECT_LT(floor.z(), 0.0) << "the particles push the floor down: its F_z is negative";
  EXPECT_LT(error, 0.005);
  // Nothing left the box.
  for (const auto& x : engine.bodies().position) {
    EXPECT_GT(x.minCoeff(), 0.0);
    EXPECT_LT(std::max(x.x(), x.y()), width);
  }
}

// ---- 10. The critical time step ----

// Two equal spheres (r = 1 cm, E = 1e8 Pa, e = 0.5, no friction, no gravity) pressed together by
// opposite external forces whose equilibrium overlap is the reference overlap 0.1 r: the stiffness
// at which the engine takes its critical step, so the linearised motion about the equilibrium is
// the oscillator that the limit is derived for.
struct PressedPair {
  protocol::WorldDefinition world;
  double press_force = 0.0;         // N
  double equilibrium_overlap = 0.0;  // m
};

constexpr double kPairRadius = 0.01;

PressedPair pressed_pair(double initial_overlap_factor) {
  PressedPair p;
  const auto grain = testing::elastic_material(1.0e8);
  p.world.gravity = Eigen::Vector3d::Zero();
  p.world.materials = {grain};
  p.world.interactions = {testing::interaction(0, 0, 0.0, 0.5)};
  p.equilibrium_overlap = 0.1 * kPairRadius;
  p.press_force = 4.0 / 3.0 * testing::effective_modulus(grain, grain) * std::sqrt(0.5 * kPairRadius) *
                  std::pow(p.equilibrium_overlap, 1.5);
  const double distance = 2.0 * kPairRadius - initial_overlap_factor * p.equilibrium_overlap;
  p.world.bodies = {testing::sphere(kPairRadius, 2500.0, 0, Eigen::Vector3d::Zero()),
                    testing::sphere(kPairRadius, 2500.0, 0, {distance, 0.0, 0.0})};
  return p;
}

double pair_time_step_limit() {
  const PressedPair p = pressed_pair(1.0);
  return DemEngine(p.world, testing::numerics()).info().time_step_limit;
}

TEST(DemCriticalTimeStep, AboveTheLimitIsRefusedNamingTheSettingAndTheLimit) {
  const PressedPair p = pressed_pair(1.0);
  const double limit = pair_time_step_limit();
  ASSERT_GT(limit, 0.0);
  std::ostringstream limit_text;
  limit_text.precision(4);
  limit_text << limit;
  scene::DemNumerics too_large = testing::numerics(1.01 * limit);
  try {
    DemEngine engine(p.world, too_large);
    ADD_FAILURE() << "a time step of 1.01 x the limit was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("/numerics/dem/time_step"), std::string::npos) << message;
    EXPECT_NE(message.find(limit_text.str()), std::string::npos) << message << " (limit " << limit_text.str() << ")";
  }
  // At the limit itself, and above it with force_time_step, it is accepted.
  EXPECT_NO_THROW(DemEngine(p.world, testing::numerics(limit)));
  too_large.force_time_step = true;
  const DemEngine forced(p.world, too_large);
  EXPECT_EQ(forced.time_step(), 1.01 * limit);
}

// Runs the pressed pair, started 5 % beyond the equilibrium overlap, at `factor` x the limit for
// 3000 steps. Returns the largest |overlap - equilibrium| over the last 500 steps divided by the
// initial one, or infinity if the engine reported a numerical failure.
double pressed_pair_growth(double factor) {
  PressedPair p = pressed_pair(1.05);
  scene::DemNumerics n = testing::numerics(factor * pair_time_step_limit());
  n.force_time_step = true;
  DemEngine engine(p.world, n);
  engine.set_external_force(0, {p.press_force, 0.0, 0.0});
  engine.set_external_force(1, {-p.press_force, 0.0, 0.0});
  const double initial = 0.05 * p.equilibrium_overlap;
  double late = 0.0;
  for (int i = 0; i < 3000; ++i) {
    if (engine.step(1).any()) return std::numeric_limits<double>::infinity();
    const double overlap = 2.0 * kPairRadius - (engine.bodies().position[1] - engine.bodies().position[0]).norm();
    const double deviation = std::abs(overlap - p.equilibrium_overlap) / initial;
    if (!std::isfinite(deviation)) return std::numeric_limits<double>::infinity();
    if (i >= 2500) late = std::max(late, deviation);
  }
  return late;
}

// Velocity Verlet with the damping force taken at the half-step velocity is, for the linearised
// oscillator, stable exactly while dt < (2 / w0)(sqrt(1 + zeta^2) - zeta): the limit the engine
// reports. So 0.9 of it must damp the perturbation (late deviation below the initial one), 1.5
// of it must blow up (growth by 10 or a numerical failure). The measured threshold factor is
// bisected and printed; it must lie in [0.9, 1.5], else the "limit" would not be the stability
// limit.
TEST(DemCriticalTimeStep, IsTheStabilityLimitOfAPressedPair) {
  const double stable = pressed_pair_growth(0.9);
  const double unstable = pressed_pair_growth(1.5);
  double low = 0.5;
  double high = 3.0;
  for (int i = 0; i < 20; ++i) {
    const double middle = 0.5 * (low + high);
    (pressed_pair_growth(middle) < 1.0 ? low : high) = middle;
  }
  std::printf("[critical step] limit %.6e s; late deviation / initial: %.3e at 0.9 x, %.3e at 1.5 x; "
              "measured stability threshold %.4f x the limit\n",
              pair_time_step_limit(), stable, unstable, 0.5 * (low + high));
  EXPECT_LT(stable, 1.0);
  EXPECT_GT(unstable, 10.0);
  EXPECT_GE(0.5 * (low + high), 0.9);
  EXPECT_LE(0.5 * (low + high), 1.5);
}

// The tangential mode of a sphere (r = 1 cm, E = 1e8 Pa) pressed onto a rigid floor by an
// external force to the reference overlap d0 = 0.1 r, no gravity. The limit is the smaller of the
// normal and the tangential (k_t = S_n 4 G*/E*, m = 1/(1/m + r^2/I) = m/3.5) modes; the
// tangential one is smaller. mu = 10 so the Coulomb cap never masks the linear behaviour. The
// sphere starts with a slip velocity of 1e-4 m/s at the contact point (mid-overlap, where the
// engine takes it). Returns the largest slip speed over steps 5500-6000 over the initial one,
// infinity on a numerical failure.
double sliding_sphere_growth(double factor, double restitution) {
  const double radius = 0.01;
  const double overlap = 0.1 * radius;
  protocol::WorldDefinition world;
  world.gravity = Eigen::Vector3d::Zero();
  world.materials = {testing::elastic_material(1.0e8), testing::rigid_material()};
  world.interactions = {testing::interaction(0, 1, 10.0, restitution)};
  world.bodies = {testing::sphere(radius, 2500.0, 0, {0.0, 0.0, radius - overlap}, {1.0e-4, 0.0, 0.0})};
  world.walls = {testing::plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1, "floor")};
  const double press = 4.0 / 3.0 * testing::effective_modulus(world.materials[0], world.materials[1]) *
                       std::sqrt(radius) * std::pow(overlap, 1.5);
  scene::DemNumerics n = testing::numerics(factor * DemEngine(world, testing::numerics()).info().time_step_limit);
  n.force_time_step = true;
  DemEngine engine(world, n);
  engine.set_external_force(0, {0.0, 0.0, -press});
  double late = 0.0;
  for (int i = 0; i < 6000; ++i) {
    if (engine.step(1).any()) return std::numeric_limits<double>::infinity();
    const double slip = engine.bodies().velocity[0].x() - engine.bodies().angular_velocity[0].y() * (radius - 0.5 * overlap);
    if (!std::isfinite(slip)) return std::numeric_limits<double>::infinity();
    if (i >= 5500) late = std::max(late, std::abs(slip) / 1.0e-4);
  }
  return late;
}

// At 0.9 of the limit the slip must be damped (late / initial < 1) for every restitution, and the
// measured threshold (bisected, printed) must lie in [0.9, 1.5] of the limit. The damping of a mode is eta sqrt(m* k) with m* the
// body's mass, so the mode's damping ratio is (eta / 2) sqrt(m* / m_mode), larger than eta / 2
// when m_mode < m* (the tangential mode of any body, the normal mode of a clump).
TEST(DemCriticalTimeStep, IsAStabilityBoundForTheTangentialModeOnAWall) {
  for (const double restitution : {0.9, 0.5, 0.3, 0.1}) {
    double low = 0.3;
    double high = 2.0;
    for (int i = 0; i < 16; ++i) {
      const double middle = 0.5 * (low + high);
      (sliding_sphere_growth(middle, restitution) < 1.0 ? low : high) = middle;
    }
    const double at_09 = sliding_sphere_growth(0.9, restitution);
    std::printf("[critical step, tangential] e = %.1f: late slip / initial at 0.9 x the limit %.3e; measured "
                "threshold %.4f x the limit\n",
                restitution, at_09, 0.5 * (low + high));
    EXPECT_LT(at_09, 1.0) << "e = " << restitution << ": unstable at 0.9 of the reported limit";
    EXPECT_GE(0.5 * (low + high), 0.9);
    EXPECT_LE(0.5 * (low + high), 1.5) << "the limit must not be far too conservative either";
  }
}

// ---- 11. Features ----

// The step is specialised on what the scene uses: only spheres -> no clump path; no friction ->
// no tangential history; no walls -> no wall loop. And each switches on when present.
TEST(DemFeatures, FollowTheScene) {
  protocol::WorldDefinition world;
  world.materials = {testing::elastic_material(), testing::rigid_material()};
  world.interactions = {testing::interaction(0, 0, 0.0, 0.5)};
  world.bodies = {testing::sphere(0.01, 2500.0, 0, Eigen::Vector3d::Zero()),
                  testing::sphere(0.01, 2500.0, 0, {0.05, 0.0, 0.0})};
  {
    const DemEngine engine(world, testing::numerics());
    EXPECT_FALSE(engine.model().features.clumps);
    EXPECT_FALSE(engine.model().features.friction);
    EXPECT_FALSE(engine.model().features.walls);
  }
  world.interactions.push_back(testing::interaction(0, 1, 0.0, 0.5));
  world.walls = {testing::plane_wall({0, 0, -0.02}, Eigen::Vector3d::UnitZ(), 1)};
  {
    const DemEngine engine(world, testing::numerics());
    EXPECT_TRUE(engine.model().features.walls);
    EXPECT_FALSE(engine.model().features.friction) << "zero friction everywhere";
  }
  world.interactions[1].friction = 0.3;
  world.bodies.push_back(testing::clump(testing::asymmetric_triplet_template(), 0.02, 2500.0, 0, {0.1, 0.0, 0.0}));
  {
    const DemEngine engine(world, testing::numerics());
    EXPECT_TRUE(engine.model().features.friction);
    EXPECT_TRUE(engine.model().features.clumps);
  }
}

}  // namespace
}  // namespace shearbox::dem
