// The DEM contact laws against closed forms: Hertz's elastic impact (peak force, peak overlap,
// duration), the calibrated restitution for both laws at two speeds, an oblique impact in gross
// sliding against rigid-body theory, and Coulomb friction of a block on an incline.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "core/restitution_damping.h"
#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

using core::damping_for_restitution;
using core::restitution_for_damping;
using testing::relative_error;

constexpr double kRadius = 0.01;      // m
constexpr double kDensity = 2500.0;   // kg/m^3
constexpr double kModulus = 1.0e8;    // Pa
constexpr double kPoisson = 0.3;

// What one impact looked like, measured by stepping one step at a time.
struct ImpactRecord {
  double peak_force = 0.0;          // N, largest normal contact force seen at a step
  double peak_overlap = 0.0;        // m
  double duration = 0.0;            // s, from the gap closing to the gap opening (interpolated)
  double approach_speed = 0.0;      // m/s, normal, before contact
  double rebound_speed = 0.0;       // m/s, normal, after separation
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // of the (moving) sphere after separation
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s, idem
};

// A sphere falling on a rigid plane z = 0 (sphere-plane), or two equal spheres approaching along
// x (sphere-sphere), no gravity. `speed` is the normal approach speed, `tangential` the sphere's
// tangential speed along x (plane only).
struct ImpactSetup {
  bool pair = false;
  double speed = 1.0;       // m/s
  double tangential = 0.0;  // m/s
  double friction = 0.0;
  double restitution = 1.0;
  scene::ContactLaw law = scene::ContactLaw::hertz_mindlin;
  double steps_per_contact = 200.0;
  // When set, the engine derives the step (this fraction of its critical step) and
  // steps_per_contact is ignored.
  std::optional<double> time_step_fraction;
};

// m*, R*, E* of the setup's contact.
struct Effective {
  double mass, radius, modulus;
};

Effective effective(const ImpactSetup& setup) {
  const auto grain = testing::elastic_material(kModulus, kPoisson, kDensity);
  const double m = testing::sphere_mass(kRadius, kDensity);
  if (setup.pair) return {0.5 * m, 0.5 * kRadius, testing::effective_modulus(grain, grain)};
  return {m, kRadius, testing::effective_modulus(grain, testing::rigid_material())};
}

// Contact duration of the undamped contact: Hertz's closed form, or pi sqrt(m*/k) (linear law,
// k the Hertz tangent stiffness at the reference overlap 0.1 r of the smaller sphere).
double undamped_duration(const ImpactSetup& setup) {
  const Effective e = effective(setup);
  if (setup.law == scene::ContactLaw::hertz_mindlin)
    return testing::hertz_impact(e.modulus, e.radius, e.mass, setup.speed).duration;
  const double stiffness = 2.0 * e.modulus * std::sqrt(e.radius * 0.1 * kRadius);
  return std::numbers::pi * std::sqrt(e.mass / stiffness);
}

// The world of the setup, the spheres `gap` (m) apart.
protocol::WorldDefinition impact_world(const ImpactSetup& setup, double gap) {
  protocol::WorldDefinition world;
  world.gravity = Eigen::Vector3d::Zero();
  world.materials = {testing::elastic_material(kModulus, kPoisson, kDensity), testing::rigid_material()};
  if (setup.pair) {
    world.interactions = {testing::interaction(0, 0, setup.friction, setup.restitution)};
    world.bodies = {testing::sphere(kRadius, kDensity, 0, Eigen::Vector3d::Zero(), {0.5 * setup.speed, 0.0, 0.0}),
                    testing::sphere(kRadius, kDensity, 0, {2.0 * kRadius + gap, 0.0, 0.0},
                                    {-0.5 * setup.speed, 0.0, 0.0})};
  } else {
    world.interactions = {testing::interaction(0, 1, setup.friction, setup.restitution)};
    world.bodies = {testing::sphere(kRadius, kDensity, 0, {0.0, 0.0, kRadius + gap},
                                    {setup.tangential, 0.0, -setup.speed})};
    world.walls = {testing::plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1, "floor")};
  }
  return world;
}

ImpactRecord run_impact(const ImpactSetup& setup) {
  // The step: the engine's (a fraction of the critical one), else from the contact time.
  scene::DemNumerics numerics = testing::numerics(undamped_duration(setup) / setup.steps_per_contact, setup.law);
  if (setup.time_step_fraction) {
    numerics.time_step.reset();
    numerics.time_step_fraction = setup.time_step_fraction;
  }
  const double dt =
      numerics.time_step ? *numerics.time_step : DemEngine(impact_world(setup, 1.0), numerics).time_step();
  // Start 5.37 steps away: the gap closes during the run, at the same phase within a step
  // whatever the speed (an integer count would leave the phase to rounding).
  DemEngine engine(impact_world(setup, 5.37 * dt * setup.speed), numerics);

  // gap(t) > 0 apart, < 0 overlapping; normal_speed > 0 approaching.
  auto gap_now = [&] {
    const auto s = engine.bodies();
    return setup.pair ? (s.position[1] - s.position[0]).norm() - 2.0 * kRadius : s.position[0].z() - kRadius;
  };
  auto normal_speed = [&] {
    const auto s = engine.bodies();
    return setup.pair ? s.velocity[0].x() - s.velocity[1].x() : -s.velocity[0].z();
  };
  auto normal_force = [&] {
    if (!setup.pair) return -engine.wall_force(0).z();  // the wall's force on the sphere is +z
    double f = 0.0;  // on sphere b (the right one), along +x
    for (const Eigen::Vector3d& force : testing::pair_slot_states(engine.data()).force) f += force.x();
    return f;
  };

  ImpactRecord r;
  r.approach_speed = normal_speed();
  double previous_gap = gap_now();
  double start = -1.0;
  const auto max_steps = static_cast<std::int64_t>(20.0 * undamped_duration(setup) / dt) + 100;
  for (std::int64_t i = 0; i < max_steps; ++i) {
    const double t_before = engine.time();
    engine.step(1);
    const double g = gap_now();
    r.peak_force = std::max(r.peak_force, normal_force());
    r.peak_overlap = std::max(r.peak_overlap, -g);
    // Linear interpolation of the crossings: exact for the free flight on the open side.
    if (start < 0.0 && previous_gap > 0.0 && g <= 0.0) start = t_before + dt * previous_gap / (previous_gap - g);
    if (start >= 0.0 && previous_gap < 0.0 && g >= 0.0) {
      r.duration = t_before + dt * (-previous_gap) / (g - previous_gap) - start;
      engine.step(2);  // clear of the contact: the velocities are final
      r.rebound_speed = -normal_speed();
      const int moving = setup.pair ? 1 : 0;
      r.velocity = engine.bodies().velocity[moving];
      r.angular_velocity = engine.bodies().angular_velocity[moving];
      return r;
    }
    previous_gap = g;
  }
  ADD_FAILURE() << "the impact did not end within " << max_steps << " steps";
  return r;
}

// ---- 1. Hertz's elastic impact ----

// Hertz's law with restitution 1 and no friction must reproduce the closed forms of the
// elastic impact. Tolerance 1 % (the issue's): at 200 steps per contact the sampling of the peak
// costs ~1e-4 and velocity Verlet's error in the duration ~(dt/t_c)^2, both far below it.
void expect_hertz_impact(bool pair) {
  ImpactSetup setup;
  setup.pair = pair;
  setup.speed = 0.5;
  const Effective e = effective(setup);
  const testing::HertzImpact expected = testing::hertz_impact(e.modulus, e.radius, e.mass, setup.speed);
  const ImpactRecord r = run_impact(setup);
  const double force_error = relative_error(r.peak_force, expected.peak_force);
  const double overlap_error = relative_error(r.peak_overlap, expected.peak_overlap);
  const double duration_error = relative_error(r.duration, expected.duration);
  std::printf("[Hertz %s] peak force %.6g N (closed form %.6g, err %.2e), peak overlap %.6g m (%.6g, err %.2e), "
              "duration %.6g s (%.6g, err %.2e), e = %.6f\n",
              pair ? "sphere-sphere" : "sphere-plane", r.peak_force, expected.peak_force, force_error,
              r.peak_overlap, expected.peak_overlap, overlap_error, r.duration, expected.duration, duration_error,
              r.rebound_speed / r.approach_speed);
  EXPECT_LT(force_error, 0.01);
  EXPECT_LT(overlap_error, 0.01);
  EXPECT_LT(duration_error, 0.01);
  // Elastic: the rebound speed equals the approach speed (energy conserved, within 1 %).
  EXPECT_NEAR(r.rebound_speed / r.approach_speed, 1.0, 0.01);
}

TEST(DemHertzImpact, SpherePlaneMatchesClosedForm) { expect_hertz_impact(false); }
TEST(DemHertzImpact, SphereSphereMatchesClosedForm) { expect_hertz_impact(true); }

// ---- 2. Restitution ----

// The measured restitution (rebound / approach normal speed, after separation) must equal the
// requested one within 2 % (the issue's), for both laws, sphere-plane and sphere-sphere, and at
// 0.1 and 1 m/s: both laws are self-similar in the speed, so e must not depend on it. The contact
// is resolved with 400 steps of the undamped contact time (e = 0.1 ends the contact much sooner).
TEST(DemRestitution, MeasuredEqualsRequestedForBothLawsAndSpeeds) {
  const double requested_values[] = {0.1, 0.5, 0.7, 0.9};
  for (const scene::ContactLaw law : {scene::ContactLaw::hertz_mindlin, scene::ContactLaw::linear}) {
    for (const double requested : requested_values) {
      // The textbook damping (Tsuji's for Hertz, the linear oscillator's for the linear law)
      // ignores the clipping at zero force: print what restitution it would really give.
      const double log_e = std::log(requested);
      const double factor = law == scene::ContactLaw::hertz_mindlin ? std::sqrt(5.0 / 6.0) : 1.0;
      const double textbook_eta = -2.0 * factor * log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
      std::printf("[restitution %s] requested %.2f: the textbook eta %.4f would give e = %.4f; calibrated eta %.4f\n",
                  law == scene::ContactLaw::hertz_mindlin ? "hertz" : "linear", requested, textbook_eta,
                  restitution_for_damping(law, textbook_eta), damping_for_restitution(law, requested));
      for (const bool pair : {false, true}) {
        for (const double speed : {0.1, 1.0}) {
          ImpactSetup setup;
          setup.pair = pair;
          setup.speed = speed;
          setup.restitution = requested;
          setup.law = law;
          setup.steps_per_contact = 400.0;
          const ImpactRecord r = run_impact(setup);
          const double measured = r.rebound_speed / r.approach_speed;
          const double error = relative_error(measured, requested);
          std::printf("    %s v = %.1f m/s: measured e = %.5f (err %.2e)\n", pair ? "sphere-sphere" : "sphere-plane",
                      speed, measured, error);
          EXPECT_LT(error, 0.02) << (law == scene::ContactLaw::hertz_mindlin ? "hertz" : "linear")
                                 << (pair ? " sphere-sphere" : " sphere-plane") << " v = " << speed
                                 << " requested e = " << requested << " measured " << measured;
        }
      }
    }
  }
}

// The same at the step the engine derives by default (scene::kDefaultTimeStepFraction, 0.2 of its
// critical step, taken at an overlap of 0.1 r, so a contact gets only ~10-30 steps). The error is
// first order in the step where the force jumps at first touch: the dashpot's eta sqrt(m* S) v_n
// is large there for a strong damping. Bounds: 10 % for e = 0.1 (measured 3.5-7.9 %), 2 % for
// e >= 0.5 (measured below 0.9 %).
TEST(DemRestitution, AtTheEnginesDefaultStep) {
  for (const scene::ContactLaw law : {scene::ContactLaw::hertz_mindlin, scene::ContactLaw::linear}) {
    for (const double requested : {0.1, 0.5, 0.7, 0.9}) {
      for (const double speed : {0.1, 1.0}) {
        ImpactSetup setup;
        setup.pair = true;
        setup.speed = speed;
        setup.restitution = requested;
        setup.law = law;
        setup.time_step_fraction = scene::kDefaultTimeStepFraction;
        const ImpactRecord r = run_impact(setup);
        const double measured = r.rebound_speed / r.approach_speed;
        std::printf("[restitution %s, default step] requested %.2f, v = %.1f m/s: measured e = %.5f (err %.2e)\n",
                    law == scene::ContactLaw::hertz_mindlin ? "hertz" : "linear", requested, speed, measured,
                    relative_error(measured, requested));
        EXPECT_LT(relative_error(measured, requested), requested < 0.5 ? 0.10 : 0.02);
      }
    }
  }
}

// ---- 3. Oblique impact in gross sliding ----

// A sphere hitting a rigid plane with v_t >> (7/2) mu (1 + e) v_n slides throughout: the
// tangential impulse is mu times the normal one, so (I = 2/5 m r^2)
//   v_t' = v_t - mu (1 + e) v_n,   w' = (5/2) mu (1 + e) v_n / r   (about +y for v_t along +x).
// Tolerance 2 % (the issue's), on the *change* of v_t (stricter than on v_t' itself) and on w'.
// The engine's lever arm is r - d/2 (contact point mid-overlap), ~0.5 % short of r here.
TEST(DemObliqueImpact, GrossSlidingMatchesRigidBodyTheory) {
  ImpactSetup setup;
  setup.speed = 0.5;
  setup.tangential = 2.0;  // 7.6 x (7/2) mu (1 + e) v_n
  setup.friction = 0.1;
  setup.restitution = 0.5;
  const ImpactRecord r = run_impact(setup);
  const double mu = setup.friction;
  const double e = setup.restitution;
  const double expected_change = mu * (1.0 + e) * setup.speed;
  const double expected_spin = 2.5 * mu * (1.0 + e) * setup.speed / kRadius;
  const double change = setup.tangential - r.velocity.x();
  const double measured_e = r.rebound_speed / r.approach_speed;
  std::printf("[oblique] e = %.5f; v_t' = %.6f m/s (theory %.6f), change %.6f (theory %.6f, err %.2e); "
              "w_y = %.5f rad/s (theory %.5f, err %.2e); with the measured e: change err %.2e, spin err %.2e\n",
              measured_e, r.velocity.x(), setup.tangential - expected_change, change, expected_change,
              relative_error(change, expected_change), r.angular_velocity.y(), expected_spin,
              relative_error(r.angular_velocity.y(), expected_spin),
              relative_error(change, mu * (1.0 + measured_e) * setup.speed),
              relative_error(r.angular_velocity.y(), 2.5 * mu * (1.0 + measured_e) * setup.speed / kRadius));
  EXPECT_LT(relative_error(r.velocity.x(), setup.tangential - expected_change), 0.02);
  EXPECT_LT(relative_error(change, expected_change), 0.02);
  EXPECT_LT(relative_error(r.angular_velocity.y(), expected_spin), 0.02);
  // No motion out of the plane of incidence.
  EXPECT_LT(std::abs(r.velocity.y()), 1e-12);
  EXPECT_LT(std::abs(r.angular_velocity.x()) + std::abs(r.angular_velocity.z()), 1e-9);
}

// ---- 4. A block on an incline ----

// A flat square clump of four spheres (mass properties by voxels) on the plane z = 0, with
// gravity tilted by theta about y instead of tilting the plane (down-slope = +x).
struct InclineRun {
  double settled_drift = 0.0;  // m, x displacement between the end of settling and the end
  double total_drift = 0.0;    // m, x displacement from the start
  double acceleration = 0.0;   // m/s^2, along +x, from the velocity over the window
  double max_spin = 0.0;       // rad/s, largest |w| in the window
  double foot_radius = 0.0;    // m
};

constexpr double kMu = 0.5;
constexpr double kGravity = 9.81;

InclineRun run_incline(double tan_theta, double settle_time, double window_end) {
  const double theta = std::atan(tan_theta);
  const double diameter = 0.02;  // m, the clump's D: feet of radius 5 mm
  protocol::WorldDefinition world;
  world.gravity = kGravity * Eigen::Vector3d(std::sin(theta), 0.0, -std::cos(theta));
  world.materials = {testing::elastic_material(1.0e7, kPoisson, kDensity), testing::rigid_material()};
  world.interactions = {testing::interaction(0, 1, kMu, 0.5)};
  // Feet just touching the floor: the template's sphere centres are in its z = 0 plane.
  const double foot = 0.25 * diameter;
  world.bodies = {testing::clump(testing::flat_square_template(), diameter, kDensity, 0, {0.0, 0.0, foot})};
  world.walls = {testing::plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1, "floor")};
  DemEngine engine(world, testing::numerics());
  const double x0 = engine.bodies().position[0].x();

  InclineRun run;
  run.foot_radius = foot;
  const auto settle_steps = static_cast<std::int64_t>(settle_time / engine.time_step());
  const auto window_steps = static_cast<std::int64_t>((window_end - settle_time) / engine.time_step());
  engine.step(settle_steps);
  const double x1 = engine.bodies().position[0].x();
  const double v1 = engine.bodies().velocity[0].x();
  const double t1 = engine.time();
  for (std::int64_t i = 0; i < window_steps; ++i) {
    engine.step(1);
    run.max_spin = std::max(run.max_spin, engine.bodies().angular_velocity[0].norm());
  }
  run.settled_drift = engine.bodies().position[0].x() - x1;
  run.total_drift = engine.bodies().position[0].x() - x0;
  run.acceleration = (engine.bodies().velocity[0].x() - v1) / (engine.time() - t1);
  return run;
}

// tan(theta) = 0.8 mu: static friction holds. After 0.2 s of settling (the vertical bounce of
// the drop by zero height is damped by e = 0.5 within a few ms) the clump must not move along
// the slope by more than 1e-6 of a foot's radius (5 nm) in the next 0.3 s; sliding at even 1 % of
// the sliding case's acceleration would move it 9e-5 m there.
TEST(DemIncline, SticksBelowTheFrictionAngle) {
  const InclineRun run = run_incline(0.8 * kMu, 0.2, 0.5);
  std::printf("[incline stick] drift after settling %.3e m (%.3e of the foot radius), from the start %.3e m, "
              "max spin %.3e rad/s\n",
              run.settled_drift, run.settled_drift / run.foot_radius, run.total_drift, run.max_spin);
  EXPECT_LT(std::abs(run.settled_drift), 1e-6 * run.foot_radius);
  // Including the settling: the tangential springs' stretch (F_t / k_t ~ 1.6 um per foot) and a
  // micro-slip while the first bounce unloads the feet; 1 % of the radius (50 um) bounds both.
  EXPECT_LT(std::abs(run.total_drift), 1e-2 * run.foot_radius);
}

// tan(theta) = 1.5 mu: it slides with a = g (sin theta - mu cos theta), within 2 % (the issue's),
// measured from the velocity between 0.05 s (sliding well established) and 0.25 s.
TEST(DemIncline, SlidesAboveTheFrictionAngleWithCoulombAcceleration) {
  const double tan_theta = 1.5 * kMu;
  const double theta = std::atan(tan_theta);
  const double expected = kGravity * (std::sin(theta) - kMu * std::cos(theta));
  const InclineRun run = run_incline(tan_theta, 0.05, 0.25);
  const double error = relative_error(run.acceleration, expected);
  std::printf("[incline slide] a = %.6f m/s^2 (theory %.6f, err %.2e), max spin %.3e rad/s\n", run.acceleration,
              expected, error, run.max_spin);
  EXPECT_LT(error, 0.02);
  // It slides flat and does not pitch: 1e-3 rad/s (measured ~5e-8) against the ~1 rad/s a tipping
  // clump would reach within the window.
  EXPECT_LT(run.max_spin, 1e-3);
}

}  // namespace
}  // namespace shearbox::dem
