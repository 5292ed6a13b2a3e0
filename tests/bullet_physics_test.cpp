// adapters/bullet: the Bullet backend against exact answers and its own stated limits. Each
// figure asserted here was measured with the defaults of scene::BulletNumerics (double precision,
// dt as given) and is written next to its assertion; docs/bullet.md collects them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "bullet/bullet_engine.h"
#include "core/restitution_damping.h"
#include "dem_test_worlds.h"

namespace shearbox::bullet {
namespace {

using dem::testing::add_box;
using dem::testing::add_lattice;
using dem::testing::clump;
using dem::testing::elastic_material;
using dem::testing::flat_square_template;
using dem::testing::interaction;
using dem::testing::LatticeOptions;
using dem::testing::plane_wall;
using dem::testing::rigid_material;
using dem::testing::sphere;

constexpr double kRadius = 2.5e-3;  // m
constexpr double kDensity = 2500.0;  // kg/m^3

// A grain material (0) and a rigid wall (1), with one interaction each way.
protocol::WorldDefinition base_world(double friction, double restitution) {
  protocol::WorldDefinition world;
  world.materials = {elastic_material(), rigid_material()};
  world.interactions = {interaction(0, 0, friction, restitution), interaction(0, 1, friction, restitution)};
  return world;
}

// Bullet's own rigid contacts, whose closed forms these tests check (the scene default is soft).
// Rigid contacts and 20 solver iterations, where these tests' tolerances were measured (the scene
// defaults, soft and 50, are for loaded packings: docs/bullet.md).
scene::BulletNumerics numerics(double time_step = 1.0e-4) {
  scene::BulletNumerics n;
  n.time_step = time_step;
  n.contact = scene::BulletContact::rigid;
  n.solver_iterations = 20;
  return n;
}

// ---- ABI: BT_USE_DOUBLE_PRECISION of the adapter matches the library ----

TEST(BulletAbi, ScalarAndLayoutMatchTheLibrary) {
  const BulletAbiCheck check = bullet_abi_check();
  EXPECT_EQ(check.adapter_scalar_size, sizeof(double));  // the tests link bullet-float64
  EXPECT_EQ(bullet_scalar_size(), check.adapter_scalar_size);
  // Computed inside the library (btRigidBody's constructor), read through the adapter's layout.
  EXPECT_EQ(check.inverse_mass_of_mass_2, 0.5);
  EXPECT_NEAR(check.gravity_z_read_back, -9.81, 1e-6);
}

// ---- free fall: Bullet integrates semi-implicit Euler ----
// v_n = v_0 + n g dt exactly; x_n = x_0 + v_0 t + g dt^2 n (n + 1) / 2, i.e. the exact parabola
// plus g t dt / 2 (first order in dt: the velocity is updated before the position).
TEST(BulletFreeFall, SemiImplicitEulerToRounding) {
  protocol::WorldDefinition world = base_world(0.5, 0.5);
  world.bodies.push_back(sphere(kRadius, kDensity, 0, {0.0, 0.0, 1.0}, {0.1, 0.0, 0.5}));
  const double dt = 1.0e-4;
  BulletEngine engine(world, numerics(dt));
  const std::int64_t steps = 2000;
  engine.step(steps);
  const double g = -9.81, t = static_cast<double>(steps) * dt, n = static_cast<double>(steps);
  const auto s = engine.bodies();
  const double exact_z = 1.0 + 0.5 * t + 0.5 * g * t * t;
  const double euler_z = 1.0 + 0.5 * t + 0.5 * g * dt * dt * n * (n + 1.0);
  EXPECT_NEAR(s.velocity[0].z(), 0.5 + g * t, 1e-12);
  EXPECT_NEAR(s.position[0].z(), euler_z, 1e-12);
  EXPECT_NEAR(s.position[0].z() - exact_z, 0.5 * g * t * dt, 1e-12);  // -0.98 mm after 0.2 s
  EXPECT_NEAR(s.position[0].x(), 0.1 * t, 1e-13);
}

// ---- restitution of a sphere dropped on a plane ----

struct Bounce {
  double restitution = 0.0;   // measured rebound / impact speed
  double max_overlap = 0.0;   // of the radius
};

Bounce drop_on_plane(double restitution, scene::BulletContact contact = scene::BulletContact::rigid,
                     double time_step = 1.0e-5) {
  protocol::WorldDefinition world = base_world(0.0, restitution);
  const double speed = 1.0;  // m/s at impact: about 6 sqrt(g D)
  world.bodies.push_back(sphere(kRadius, kDensity, 0, {0.0, 0.0, kRadius + 2.0e-3}, {0.0, 0.0, -speed}));
  world.walls.push_back(plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1));
  world.gravity.setZero();  // the impact speed alone (units: time 1 s)
  scene::BulletNumerics n = numerics(time_step);
  n.contact = contact;
  BulletEngine engine(world, n);
  Bounce bounce;
  bool touched = false;
  for (int i = 0; i < 20000; ++i) {
    engine.step(1);
    const auto stats = engine.contact_statistics();
    bounce.max_overlap = std::max(bounce.max_overlap, stats.max_overlap_ratio);
    if (stats.contact_count > 0) touched = true;
    if (touched && stats.contact_count == 0 && engine.bodies().velocity[0].z() > 0.0) break;
  }
  bounce.restitution = engine.bodies().velocity[0].z() / speed;
  return bounce;
}

TEST(BulletRestitution, RigidSphereOnPlaneGivesTheRequestedCoefficient) {
  // Measured: the rigid contact's velocity target e v_n is met by the solver to 1e-12 for
  // e = 0.3 ... 1 (a contact acts from touch on: kContactProcessingThreshold). Bound 1e-6.
  for (const double e : {0.3, 0.5, 0.7, 0.9, 1.0}) {
    const Bounce bounce = drop_on_plane(e);
    std::printf("[ measured ] rigid e = %.2f: e_measured = %.12f, max overlap %.3g r\n", e, bounce.restitution,
                bounce.max_overlap);
    EXPECT_NEAR(bounce.restitution, e, 1e-6) << "e = " << e;
  }
}

// omega = sqrt(k / m*) of the drop's sphere on the rigid plane: k = 2 E* sqrt(R* d_ref) with
// R* = r, d_ref = 0.1 r (the default reference_overlap), E* = E / (1 - nu^2), m* = m.
double drop_omega() {
  const double effective_modulus = 1.0e8 / (1.0 - 0.3 * 0.3);  // elastic_material()
  const double stiffness = 2.0 * effective_modulus * std::sqrt(kRadius * 0.1 * kRadius);
  const double mass = kDensity * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
  return std::sqrt(stiffness / mass);  // 3.26e4 rad/s
}

TEST(BulletRestitution, SoftContactGivesTheRequestedCoefficientWhereTheStepResolvesTheContact) {
  // Bullet's row calibrated to the DEM's linear law (soft_contact.h). Measured at omega dt = 0.1:
  // 0.3004 / 0.4981 / 0.6972 / 0.8990 for 0.3 / 0.5 / 0.7 / 0.9. At omega dt = 0.3 where the
  // sphere first touches within a step moves e by up to +-10 % for e = 0.3 (measured 0.341 /
  // 0.533 / 0.716 for 0.3 / 0.5 / 0.7 at this drop's phase, 0.82 of a step; soft_contact.h
  // predicts 0.348 / 0.539 / 0.719 there), so the 3 % is asserted at 0.1.
  const double omega_step = 0.1;
  for (const double e : {0.3, 0.5, 0.7, 0.9}) {
    const Bounce bounce = drop_on_plane(e, scene::BulletContact::soft, omega_step / drop_omega());
    std::printf("[ measured ] soft e = %.2f, omega dt = %.2f: e_measured = %.4f, max overlap %.3g r\n", e,
                omega_step, bounce.restitution, bounce.max_overlap);
    EXPECT_NEAR(bounce.restitution, e, 0.03 * e) << "e = " << e << ", omega dt = " << omega_step;
  }
}

TEST(BulletRestitution, SoftContactWarnsWithTheStepThatWouldGiveTheRequest) {
  // At the default step omega dt = 3.3 for this sphere: e = 0.5 cannot be met. The engine says
  // what it gives and which step would give the request; both are checked by dropping the sphere.
  const double e = 0.5;
  protocol::WorldDefinition world = base_world(0.0, e);
  world.bodies.push_back(sphere(kRadius, kDensity, 0, {0.0, 0.0, 1.0}));
  world.walls.push_back(plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1));
  scene::BulletNumerics n = numerics(1.0e-4);
  n.contact = scene::BulletContact::soft;
  const BulletEngine engine(world, n);
  ASSERT_EQ(engine.soft_contact_checks().size(), 1u);  // grain-grain has no wall and one body: no pair
  const SoftContactCheck& check = engine.soft_contact_checks()[0];
  const std::string warning = soft_contact_warning(check, n.time_step);
  std::printf("[ measured ] %s\n", warning.c_str());
  EXPECT_NE(warning.find("'grain' and 'wall'"), std::string::npos);
  EXPECT_NE(warning.find("time_step <= "), std::string::npos);
  EXPECT_NEAR(check.omega_step, drop_omega() * 1.0e-4, 1e-9);
  EXPECT_GT(std::abs(check.given_lowest - e), 0.03 * e);  // measured: 0.10 to 1.47 (mean 0.71)
  // One drop lands at one phase: inside the range the engine states, and off the request.
  const Bounce at_default = drop_on_plane(e, scene::BulletContact::soft, 1.0e-4);
  std::printf("[ measured ] soft e = %.2f at dt = 1e-4 s: e_measured = %.4f, reported %.4f (%.4f to %.4f)\n", e,
              at_default.restitution, check.given_restitution, check.given_lowest, check.given_highest);
  EXPECT_GE(at_default.restitution, check.given_lowest - 0.01);
  EXPECT_LE(at_default.restitution, check.given_highest + 0.01);
  EXPECT_GT(std::abs(at_default.restitution - e), 0.03 * e);
  // The step it names gives the request within the tolerance, and warns no more.
  ASSERT_GT(check.largest_time_step, 0.0);
  EXPECT_LE(check.largest_time_step * drop_omega(), 2.0 * core::damping_for_restitution(scene::ContactLaw::linear, e));
  n.time_step = check.largest_time_step;
  EXPECT_TRUE(BulletEngine(world, n).soft_contact_checks().empty());
  EXPECT_NEAR(drop_on_plane(e, scene::BulletContact::soft, check.largest_time_step).restitution, e, 0.03 * e);
}

// ---- a sphere resting on a plane ----

TEST(BulletResting, SphereOnPlaneCarriesItsWeightWithSmallPenetration) {
  protocol::WorldDefinition world = base_world(0.5, 0.5);
  world.bodies.push_back(sphere(kRadius, kDensity, 0, {0.0, 0.0, kRadius}));
  world.walls.push_back(plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1));
  BulletEngine engine(world, numerics());
  double max_overlap = 0.0;
  for (int i = 0; i < 5000; ++i) {
    engine.step(1);
    max_overlap = std::max(max_overlap, engine.contact_statistics().max_overlap_ratio);
  }
  const double weight = world.bodies[0].mass * 9.81;
  const Eigen::Vector3d force = engine.wall_force(0);
  std::printf("[ measured ] resting: max overlap %.3g r, wall force z / weight = %.12f, drift %.3g m\n", max_overlap,
              -force.z() / weight, engine.bodies().position[0].z() - kRadius);
  // The particle pushes the wall down (the force of the particles ON the wall).
  EXPECT_NEAR(force.z(), -weight, 1e-9 * weight);
  EXPECT_NEAR(force.x(), 0.0, 1e-12 * weight);
  // Measured: 0 (split impulse removes each step's g dt^2 of sinking before it accumulates);
  // bound 1e-3 of the radius.
  EXPECT_LT(max_overlap, 1e-3);
}

// ---- the incline threshold: a flat 4-sphere clump sticks below tan(theta) = mu ----

double incline_travel(double tan_theta, double friction, double duration) {
  protocol::WorldDefinition world = base_world(friction, 0.5);
  const double diameter = 0.01;
  // The square lies flat on its four feet (radius D/4) on the plane z = 0.
  world.bodies.push_back(clump(flat_square_template(), diameter, kDensity, 0, {0.0, 0.0, 0.25 * diameter}));
  world.walls.push_back(plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1));
  const double theta = std::atan(tan_theta);
  world.gravity = 9.81 * Eigen::Vector3d(std::sin(theta), 0.0, -std::cos(theta));  // the plane tilted
  BulletEngine engine(world, numerics());
  engine.step(std::llround(duration / engine.time_step()));
  return engine.bodies().position[0].x();
}

TEST(BulletIncline, FlatClumpSticksBelowAndSlidesAboveTheFrictionAngle) {
  const double mu = 0.5, duration = 0.3, g = 9.81;
  const double below = incline_travel(0.45, mu, duration);
  const double above = incline_travel(0.55, mu, duration);
  const double theta = std::atan(0.55);
  const double expected = 0.5 * g * (std::sin(theta) - mu * std::cos(theta)) * duration * duration;
  std::printf("[ measured ] incline: travel at tan 0.45 = %.3g m, at tan 0.55 = %.6g m (Coulomb %.6g m)\n", below,
              above, expected);
  // Sticks: measured creep 4.1e-6 m = 4e-4 D in 0.3 s (a foot whose gap opens above 0 skips a
  // step; see kContactProcessingThreshold). Bound 1e-3 D.
  EXPECT_LT(std::abs(below), 1e-3 * 0.01);
  // Slides as Coulomb's law says: measured 0.0191535 m against 0.0193403 m (-1.0 %). Bound 3 %.
  EXPECT_NEAR(above, expected, 0.03 * expected);
}

// ---- friction anisotropy: Bullet's friction is a pyramid, not a cone ----

// Deceleration of a flat clump sliding on a plane at speed v0 along `direction`, over 0.05 s.
double sliding_deceleration(const Eigen::Vector3d& direction, bool velocity_dependent) {
  protocol::WorldDefinition world = base_world(0.5, 0.5);
  const double diameter = 0.01;
  protocol::BodyDefinition body = clump(flat_square_template(), diameter, kDensity, 0, {0.0, 0.0, 0.25 * diameter});
  body.velocity = 0.5 * direction.normalized();
  world.bodies.push_back(body);
  world.walls.push_back(plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1));
  scene::BulletNumerics n = numerics();
  n.velocity_dependent_friction_direction = velocity_dependent;
  BulletEngine engine(world, n);
  engine.step(10);  // settle the contacts
  const double v0 = engine.bodies().velocity[0].norm();
  const double t = 0.05;
  engine.step(std::llround(t / engine.time_step()));
  return (v0 - engine.bodies().velocity[0].norm()) / t;
}

TEST(BulletFriction, PyramidAnisotropyMeasured) {
  const double mu_g = 0.5 * 9.81;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), diagonal(1.0, 1.0, 0.0);
  const double on_x = sliding_deceleration(x, true), on_diagonal = sliding_deceleration(diagonal, true);
  const double off_x = sliding_deceleration(x, false), off_diagonal = sliding_deceleration(diagonal, false);
  std::printf("[ measured ] sliding deceleration / mu g: velocity-dependent direction on: x %.6f, diagonal %.6f "
              "(ratio %.6f); off: x %.6f, diagonal %.6f (ratio %.6f)\n",
              on_x / mu_g, on_diagonal / mu_g, on_diagonal / on_x, off_x / mu_g, off_diagonal / mu_g,
              off_diagonal / off_x);
  // On (the default): the first friction row lies along the sliding velocity: nearly isotropic.
  // Measured: x 1.0007 mu g, diagonal 1.0099 mu g, ratio 1.0092. Bound 2 %.
  EXPECT_NEAR(on_x / mu_g, 1.0, 0.02);
  EXPECT_NEAR(on_diagonal / on_x, 1.0, 0.02);
  // Off: a fixed tangent basis (btPlaneSpace1: x and y here), each row clamped at mu N on its
  // own: the diagonal sees both rows at their limit, sqrt(2) mu N. Measured: x 1.0533 mu g,
  // diagonal 1.4202 mu g, ratio 1.3484 (with split impulse on, 1.0278 and 1.4253: Baumgarte's
  // correction in the normal row raises the normal impulse a little, and each row's cap with it).
  // Bound: the diagonal within 2 % of sqrt(2) mu g, x within 8 %, the ratio in [1.3, sqrt(2) x 1.02].
  EXPECT_NEAR(off_diagonal / mu_g, std::numbers::sqrt2, 0.02 * std::numbers::sqrt2);
  EXPECT_NEAR(off_x / mu_g, 1.0, 0.08);
  EXPECT_LE(off_diagonal / off_x, 1.02 * std::numbers::sqrt2);
  EXPECT_GE(off_diagonal / off_x, 1.3);
}

// ---- similarity: alpha = 4 bit for bit, alpha = 0.1 and 100 to a tolerance ----

// A small settling world: a lattice of clumps and spheres falling into a box of planes.
protocol::WorldDefinition small_world() {
  protocol::WorldDefinition world = base_world(0.5, 0.6);
  const double diameter = 0.005;
  const std::vector<protocol::BodyDefinition> kinds = {
      clump(flat_square_template(), diameter, kDensity, 0, Eigen::Vector3d::Zero()),
      sphere(0.5 * diameter * 0.6, kDensity, 0, Eigen::Vector3d::Zero())};
  LatticeOptions o;
  o.nx = 3;
  o.ny = 3;
  o.nz = 3;
  o.spacing = 1.3 * diameter;
  o.low = Eigen::Vector3d(diameter, diameter, diameter);
  o.jitter = 0.05 * diameter;
  o.speed = 0.05;
  o.spin = 5.0;
  add_lattice(world.bodies, kinds, o);
  add_box(world.walls, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(5.0 * diameter), 1);
  return world;
}

protocol::WorldDefinition scaled(protocol::WorldDefinition world, double alpha) {
  const double root = std::sqrt(alpha);
  for (auto& body : world.bodies) {
    body.scale *= alpha;
    body.mass *= alpha * alpha * alpha;
    body.principal_moments *= alpha * alpha * alpha * alpha * alpha;
    body.position *= alpha;
    body.velocity *= root;
    body.angular_velocity /= root;
  }
  for (auto& wall : world.walls) {
    wall.point *= alpha;
    wall.velocity *= root;
  }
  for (auto& material : world.materials) material.youngs_modulus *= alpha;
  return world;
}

struct Dimensionless {
  std::vector<Eigen::Vector3d> position, velocity;
};

Dimensionless run_scaled(double alpha, std::int64_t steps) {
  const protocol::WorldDefinition world = scaled(small_world(), alpha);
  BulletEngine engine(world, numerics(2.0e-4 * std::sqrt(alpha)));
  engine.step(steps);
  Dimensionless d;
  for (std::size_t b = 0; b < world.bodies.size(); ++b) {
    d.position.push_back(engine.bodies().position[b] / alpha);
    d.velocity.push_back(engine.bodies().velocity[b] / std::sqrt(alpha));
  }
  return d;
}

double largest_difference(const Dimensionless& a, const Dimensionless& b, double diameter, double speed) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    worst = std::max(worst, (a.position[i] - b.position[i]).norm() / diameter);
    worst = std::max(worst, (a.velocity[i] - b.velocity[i]).norm() / speed);
  }
  return worst;
}

TEST(BulletSimilarity, AlphaFourIsBitwiseAndExtremeAlphasAgree) {
  const std::int64_t steps = 400;  // 0.08 s: the lattice falls and its lowest layer hits the floor
  const Dimensionless reference = run_scaled(1.0, steps);
  const Dimensionless four = run_scaled(4.0, steps);
  for (std::size_t i = 0; i < reference.position.size(); ++i) {
    EXPECT_EQ(four.position[i], reference.position[i]) << "body " << i;
    EXPECT_EQ(four.velocity[i], reference.velocity[i]) << "body " << i;
  }
  const double diameter = 0.005, speed = std::sqrt(9.81 * diameter);
  for (const double alpha : {0.1, 100.0}) {
    for (const std::int64_t n : {std::int64_t{50}, std::int64_t{100}, std::int64_t{200}, steps}) {
      const double difference = largest_difference(run_scaled(alpha, n), run_scaled(1.0, n), diameter, speed);
      std::printf("[ measured ] alpha = %g, %lld steps: largest difference %.3g (of D, of sqrt(g D))\n", alpha,
                  static_cast<long long>(n), difference);
    }
    // Rounding differences only (the scaled inputs differ in their last bits): measured 2.3e-14
    // (alpha 0.1) and 1.9e-14 (alpha 100) after 400 steps. Bound 1e-9.
    const double difference = largest_difference(run_scaled(alpha, steps), reference, diameter, speed);
    EXPECT_LT(difference, 1e-9) << "alpha = " << alpha;
  }
}

// ---- determinism: the same world twice in one process ----

TEST(BulletDeterminism, TwoRunsAreBitIdentical) {
  const Dimensionless a = run_scaled(1.0, 200);
  const Dimensionless b = run_scaled(1.0, 200);
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    EXPECT_EQ(a.position[i], b.position[i]);
    EXPECT_EQ(a.velocity[i], b.velocity[i]);
  }
}

// ---- growth and walls ----

TEST(BulletGrowth, SizeScaleMovesTheSpheresAndKeepsTheMass) {
  protocol::WorldDefinition world = base_world(0.5, 0.5);
  const double diameter = 0.01;
  world.bodies.push_back(clump(flat_square_template(), diameter, kDensity, 0, {0.0, 0.0, 0.125 * diameter}));
  world.walls.push_back(plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1));
  BulletEngine engine(world, numerics());
  engine.set_size_scale(0.5);  // feet of radius D/8 at height D/8: resting
  engine.step(2000);
  EXPECT_NEAR(engine.bodies().position[0].z(), 0.125 * diameter, 1e-3 * diameter);
  // Full size: the plane pushes the clump up to rest on feet of radius D/4.
  for (int i = 1; i <= 200; ++i) {
    engine.set_size_scale(0.5 + 0.5 * i / 200.0);
    engine.step(1);
  }
  engine.step(3000);
  EXPECT_NEAR(engine.bodies().position[0].z(), 0.25 * diameter, 1e-3 * diameter);
  EXPECT_NEAR(-engine.wall_force(0).z(), world.bodies[0].mass * 9.81, 1e-6 * world.bodies[0].mass * 9.81);
}

TEST(BulletWalls, MovingPanelDragsAGrainByFriction) {
  // A panel floor moving at v along x under a resting sphere: friction accelerates the sphere
  // (it rolls: the contact point matches the floor after the slip phase, v_centre = 2/7 v).
  protocol::WorldDefinition world = base_world(0.5, 0.5);
  world.bodies.push_back(sphere(kRadius, kDensity, 0, {0.0, 0.0, kRadius}));
  protocol::WallDefinition floor;
  floor.shape = protocol::WallShape::panel;
  floor.material = 1;
  floor.normal = Eigen::Vector3d::UnitZ();
  floor.axis_u = Eigen::Vector3d::UnitX();
  floor.half_length_u = floor.half_length_v = 0.05;
  world.walls.push_back(floor);
  BulletEngine engine(world, numerics());
  engine.step(100);
  const double v = 0.1;
  engine.set_wall_velocity(0, Eigen::Vector3d(v, 0.0, 0.0));
  engine.step(2000);
  EXPECT_NEAR(engine.wall_point(0).x(), v * 2000 * 1e-4, 1e-12);
  EXPECT_NEAR(engine.bodies().velocity[0].x(), 2.0 / 7.0 * v, 1e-3 * v);
  // Once rolling, no friction force is needed: the wall's x-force goes back to zero.
  EXPECT_NEAR(engine.wall_force(0).x(), 0.0, 1e-9);
  // move_wall teleports without a velocity kick.
  engine.set_wall_velocity(0, Eigen::Vector3d::Zero());
  engine.move_wall(0, Eigen::Vector3d(0.0, 0.0, -1.0e-3));
  engine.step(1);
  EXPECT_NEAR(engine.bodies().velocity[0].z(), -9.81 * 1e-4, 1e-9);
}

// The blob carries the bodies, the walls and the size scale; one of another engine is refused.
TEST(BulletState, StateRoundTrips) {
  const protocol::WorldDefinition world = small_world();
  BulletEngine a(world, numerics());
  a.step(50);
  const scene::EngineState state = a.save_state();
  EXPECT_EQ(state.engine, "bullet");
  BulletEngine b(world, numerics());
  b.restore_state(state);
  EXPECT_EQ(b.steps_taken(), 50);
  for (std::size_t i = 0; i < world.bodies.size(); ++i) {
    EXPECT_EQ(b.bodies().position[i], a.bodies().position[i]);
    EXPECT_EQ(b.bodies().velocity[i], a.bodies().velocity[i]);
  }
  for (int w = 0; w < static_cast<int>(world.walls.size()); ++w) EXPECT_EQ(b.wall_point(w), a.wall_point(w));
  scene::EngineState wrong = state;
  wrong.engine = "dem";
  EXPECT_THROW(b.restore_state(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace shearbox::bullet
