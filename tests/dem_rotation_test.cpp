// Free rotation of a rigid clump in the DEM engine: a torque-free asymmetric body must keep its
// rotational energy and its space-frame angular momentum, with both rotation schemes
// (numerics.dem.rotation_scheme), and the splitting scheme must do better than paper_euler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <random>

#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

struct RotationDrift {
  double energy = 0.0;    // max |E - E0| / E0 over the run
  double momentum = 0.0;  // max |L - L0| / |L0| over the run
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};

// Three unequal spheres (distinct principal moments, by voxels), turned by a generic orientation,
// spinning at |w| = 10 rad/s about a generic axis, no gravity, no contacts: 1e5 steps with
// |w| dt = 0.01.
RotationDrift free_rotation_drift(scene::RotationScheme scheme) {
  protocol::WorldDefinition world;
  world.gravity = Eigen::Vector3d::Zero();
  world.materials = {testing::elastic_material()};
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));
  protocol::BodyDefinition body =
      testing::clump(testing::asymmetric_triplet_template(), 0.02, 2500.0, 0, Eigen::Vector3d::Zero(), turn);
  const double spin = 10.0;  // rad/s
  body.angular_velocity = spin * Eigen::Vector3d(0.3, 1.0, -0.6).normalized();
  world.bodies = {body};
  scene::DemNumerics numerics = testing::numerics(0.01 / spin);
  numerics.rotation_scheme = scheme;
  DemEngine engine(world, numerics);

  const Eigen::Vector3d inertia = engine.model().body_inertia[0];
  auto energy_and_momentum = [&] {
    const Eigen::Quaterniond& q = engine.bodies().orientation[0];
    const Eigen::Vector3d body_w = q.conjugate() * engine.bodies().angular_velocity[0];
    return std::pair{rotational_energy(body_w, inertia), space_angular_momentum(q, body_w, inertia)};
  };
  const auto [energy0, momentum0] = energy_and_momentum();
  RotationDrift drift;
  drift.moments = inertia;
  for (int i = 0; i < 100'000; ++i) {
    engine.step(1);
    const auto [energy, momentum] = energy_and_momentum();
    drift.energy = std::max(drift.energy, std::abs(energy - energy0) / energy0);
    drift.momentum = std::max(drift.momentum, (momentum - momentum0).norm() / momentum0.norm());
  }
  return drift;
}

// Bounds, from the measured drifts (printed), with margins of ~30 and ~100:
//   splitting: symplectic, so the energy error stays bounded at O((w dt)^2) (measured 3.6e-8):
//     bound 1e-6. Each sub-rotation keeps the space L exactly up to rounding (measured 1.2e-13
//     over 1e5 steps; 1.9e-11 with the earlier sin/cos sub-rotations, whose rounded pairs biased
//     |L|): bound 1e-11.
//   paper_euler: explicit Euler, first order, its errors grow with the run (measured 0.13 in
//     energy, 0.06 in L): bound 0.5 on both, to catch a change of behaviour; and it must be worse
//     than splitting on both figures.
TEST(DemRotation, TorqueFreeAsymmetricClumpConservesEnergyAndMomentum) {
  const RotationDrift splitting = free_rotation_drift(scene::RotationScheme::splitting);
  const RotationDrift euler = free_rotation_drift(scene::RotationScheme::paper_euler);
  std::printf("[rotation] principal moments (%.4e, %.4e, %.4e) kg m^2, 1e5 steps at w dt = 0.01\n",
              splitting.moments.x(), splitting.moments.y(), splitting.moments.z());
  std::printf("[rotation] splitting:   max energy drift %.3e, max angular momentum drift %.3e\n", splitting.energy,
              splitting.momentum);
  std::printf("[rotation] paper_euler: max energy drift %.3e, max angular momentum drift %.3e\n", euler.energy,
              euler.momentum);
  // Distinct principal moments, so the motion is a real tumbling.
  EXPECT_GT(splitting.moments.y() - splitting.moments.x(), 0.05 * splitting.moments.y());
  EXPECT_GT(splitting.moments.z() - splitting.moments.y(), 0.05 * splitting.moments.z());
  EXPECT_LT(splitting.energy, 1e-6);
  EXPECT_LT(splitting.momentum, 1e-11);
  EXPECT_LT(euler.energy, 0.5);
  EXPECT_LT(euler.momentum, 0.5);
  EXPECT_LT(splitting.energy, euler.energy);
  EXPECT_LT(splitting.momentum, euler.momentum);
}

// The engine turns and kicks its clumps kRotationBatch at a time in lanes (kick_and_turn_clumps,
// kick_clumps): each body must come out bit for bit as when turned alone, one by one, or a result
// would depend on its neighbours in the layout; and its R and w must be Eigen's R(q) and R w_b to
// the bit, as the drift and the kick made them before the lanes. Eight bodies of random
// orientation, momentum, torque and inertia; two of them turn by more than the series' range
// (tan^2(phi/2) >= 1e-6, the division), one does not turn at all.
TEST(DemRotation, ABatchTurnsAndKicksEachBodyBitForBitAsAlone) {
  static_assert(kRotationBatch == 8, "the test fills one batch");
  std::mt19937_64 random(20261223);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  struct Clumps {
    Eigen::Quaterniond orientation[kRotationBatch];
    Eigen::Matrix3d rotation[kRotationBatch];
    Eigen::Vector3d body_angular_velocity[kRotationBatch];
    Eigen::Vector3d angular_velocity[kRotationBatch];
    ClumpRotationArrays arrays(int n, const Eigen::Vector3d* torque, const Eigen::Vector3d* inertia,
                               const Eigen::Vector3d* inverse_inertia) {
      return ClumpRotationArrays{orientation, rotation, body_angular_velocity, angular_velocity,
                                 torque,      inertia,  inverse_inertia}
          .from(n);
    }
  } batch, alone;
  Eigen::Vector3d torque[kRotationBatch];
  Eigen::Vector3d inertia[kRotationBatch];
  Eigen::Vector3d inverse_inertia[kRotationBatch];
  const double time_step = 1e-5;  // s
  for (int n = 0; n < kRotationBatch; ++n) {
    batch.orientation[n] = Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized();
    batch.rotation[n] = batch.orientation[n].toRotationMatrix();
    inertia[n] = Eigen::Vector3d(1e-9 * (1.5 + unit(random)), 1e-9 * (1.5 + unit(random)), 1e-9 * (1.5 + unit(random)));
    inverse_inertia[n] = inertia[n].cwiseInverse();
    // |w| dt ~ 1e-3 rad a step: the series; n = 6, 7: ~0.3 rad, the division
    const double spin = n >= 6 ? 3e4 : 1e2;  // rad/s
    batch.body_angular_velocity[n] = spin * Eigen::Vector3d(unit(random), unit(random), unit(random));
    batch.angular_velocity[n] = batch.rotation[n] * batch.body_angular_velocity[n];
    torque[n] = 1e-7 * Eigen::Vector3d(unit(random), unit(random), unit(random));  // N m: ~1 rad/s^2 / 1e4
  }
  batch.body_angular_velocity[3].setZero();
  torque[3].setZero();
  alone = batch;
  Eigen::Quaterniond initial[kRotationBatch];
  std::copy(std::begin(batch.orientation), std::end(batch.orientation), std::begin(initial));
  for (int n = 0; n < kRotationBatch; ++n)
    kick_and_turn_clumps(alone.arrays(n, torque, inertia, inverse_inertia), 1, time_step);
  kick_and_turn_clumps(batch.arrays(0, torque, inertia, inverse_inertia), kRotationBatch, time_step);
  for (int n = 0; n < kRotationBatch; ++n) {
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(batch.orientation[n].coeffs()[i], alone.orientation[n].coeffs()[i]) << "body " << n;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(batch.body_angular_velocity[n][i], alone.body_angular_velocity[n][i]) << "body " << n;
      EXPECT_EQ(batch.angular_velocity[n][i], alone.angular_velocity[n][i]) << "body " << n;
    }
    EXPECT_TRUE(batch.rotation[n] == alone.rotation[n]) << "body " << n;
    // Eigen's R(q) and R w_b, to the bit.
    EXPECT_TRUE(batch.rotation[n] == batch.orientation[n].toRotationMatrix()) << "body " << n;
    const Eigen::Vector3d space = batch.rotation[n] * batch.body_angular_velocity[n];
    for (int i = 0; i < 3; ++i) EXPECT_EQ(batch.angular_velocity[n][i], space[i]) << "body " << n << " row " << i;
  }
  // And they did turn, by about |w| dt (1e-3 rad; 0.3 rad for the last two), but for body 3.
  for (int n = 0; n < kRotationBatch; ++n) {
    const double angle = batch.orientation[n].angularDistance(initial[n]);
    if (n == 3)
      EXPECT_LT(angle, 1e-12);
    else
      EXPECT_GT(angle, n >= 6 ? 0.01 : 1e-5) << "body " << n;
  }

  // The second half kick (kick_clumps): the batch as alone, and Eigen's w_b + dt/2 I^-1 R^T T and
  // R w_b to the bit, as the gather's kick made them before the lanes.
  for (int n = 0; n < kRotationBatch; ++n) torque[n] = 1e-7 * Eigen::Vector3d(unit(random), unit(random), unit(random));
  Eigen::Vector3d expected[kRotationBatch];
  for (int n = 0; n < kRotationBatch; ++n)
    expected[n] = batch.body_angular_velocity[n] +
                  0.5 * time_step * inverse_inertia[n].cwiseProduct(batch.rotation[n].transpose() * torque[n]);
  for (int n = 0; n < kRotationBatch; ++n) kick_clumps(alone.arrays(n, torque, inertia, inverse_inertia), 1, time_step);
  kick_clumps(batch.arrays(0, torque, inertia, inverse_inertia), kRotationBatch, time_step);
  for (int n = 0; n < kRotationBatch; ++n) {
    const Eigen::Vector3d space = batch.rotation[n] * expected[n];
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(batch.body_angular_velocity[n][i], alone.body_angular_velocity[n][i]) << "body " << n;
      EXPECT_EQ(batch.angular_velocity[n][i], alone.angular_velocity[n][i]) << "body " << n;
      EXPECT_EQ(batch.body_angular_velocity[n][i], expected[n][i]) << "body " << n;
      EXPECT_EQ(batch.angular_velocity[n][i], space[i]) << "body " << n << " row " << i;
    }
  }
}

}  // namespace
}  // namespace shearbox::dem
