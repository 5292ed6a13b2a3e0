// The force-chain measure (protocol/force_chains.h) on contact sets whose chains are known, on a
// sampled exponential force distribution, and on a settled column of spheres where the forces
// have a closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dem/dem_engine.h"
#include "dem_test_worlds.h"
#include "protocol/force_chains.h"

namespace shearbox::protocol {
namespace {

ContactView contact(int a, int b, double force) { return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), force, a, b}; }

// Bodies 0..4 on a straight line along x, 1 m apart, carrying 3 N; bodies 5..9 each beside one
// of them (1 m along y), touching it with 1 N. <f> = 2 N: the line is the strong network, one
// chain of 5 bodies spanning 4 m; the weak contacts are no part of it.
TEST(ForceChains, AStraightStrongLineIsOneChainAndWeakContactsAreNot) {
  std::vector<Eigen::Vector3d> positions;
  for (int i = 0; i < 5; ++i) positions.emplace_back(i, 0.0, 0.0);
  for (int i = 0; i < 5; ++i) positions.emplace_back(i, 1.0, 0.0);
  std::vector<ContactView> contacts;
  for (int i = 0; i < 4; ++i) contacts.push_back(contact(i, i + 1, 3.0));
  for (int i = 0; i < 5; ++i) contacts.push_back(contact(i, i + 5, 1.0));
  contacts.push_back(contact(2, kWallBody, 50.0));  // walls are left out
  const ForceChainFigures f = measure_force_chains(contacts, positions, 1.0);
  EXPECT_EQ(f.contacts, 9);
  EXPECT_DOUBLE_EQ(f.mean_force, 17.0 / 9.0);
  EXPECT_DOUBLE_EQ(f.strong_fraction, 4.0 / 9.0);
  EXPECT_DOUBLE_EQ(f.strong_force_share, 12.0 / 17.0);
  EXPECT_DOUBLE_EQ(f.largest_force_ratio, 3.0 / (17.0 / 9.0));
  EXPECT_EQ(f.chains, 1);
  EXPECT_EQ(f.longest_chain_bodies, 5);
  EXPECT_DOUBLE_EQ(f.mean_chain_bodies, 5.0);
  EXPECT_DOUBLE_EQ(f.longest_chain_span, 4.0);
}

// A staircase of strong contacts turning 90 degrees at every body: no link continues the last
// within 45 degrees, so no chain of 3 bodies; at 100 degrees allowed, it is one chain of 5 whose
// span is the diagonal.
TEST(ForceChains, ChainsBreakWhereTheLinksTurnMoreThanTheAngle) {
  const std::vector<Eigen::Vector3d> positions{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {5, 5, 5}};
  std::vector<ContactView> contacts{contact(0, 1, 4.0), contact(1, 2, 4.0), contact(2, 3, 4.0), contact(3, 4, 4.0),
                                    contact(4, 5, 0.5)};
  const ForceChainFigures strict = measure_force_chains(contacts, positions, 1.0);
  EXPECT_EQ(strict.chains, 0);
  const ForceChainFigures loose = measure_force_chains(contacts, positions, 1.0, 100.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(loose.chains, 1);
  EXPECT_EQ(loose.longest_chain_bodies, 5);
  EXPECT_DOUBLE_EQ(loose.longest_chain_span, std::sqrt(8.0));
}

// Two sphere contacts of one clump pair are one contact of their summed force; a pair in tension
// (a negative sum) is no contact.
TEST(ForceChains, SphereContactsOfOnePairAreMergedAndTensionIsLeftOut) {
  const std::vector<Eigen::Vector3d> positions{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<ContactView> contacts{contact(0, 1, 1.0), contact(1, 0, 2.0), contact(1, 2, 1.0),
                                          contact(1, 2, -2.0)};
  const ForceChainFigures f = measure_force_chains(contacts, positions, 1.0);
  EXPECT_EQ(f.contacts, 1);
  EXPECT_DOUBLE_EQ(f.mean_force, 3.0);
  EXPECT_EQ(f.strong_fraction, 0.0);
}

// Forces drawn from P(f) = exp(-f / f0) / f0 (40000 pairs, fixed seed): above the mean the tail
// decays at beta = 1 in units of <f>; the estimate is within 3 % (its standard error is
// 1 / sqrt(n_strong) = 0.8 %), and the strong fraction is exp(-1) = 0.368 within 0.01.
TEST(ForceChains, TailDecayRateOfAnExponentialDistributionIsOne) {
  std::mt19937_64 random(7);
  std::exponential_distribution<double> force(1.0 / 2.5);
  std::vector<Eigen::Vector3d> positions;
  std::vector<ContactView> contacts;
  for (int i = 0; i < 40000; ++i) {
    positions.emplace_back(2.0 * i, 0.0, 0.0);
    positions.emplace_back(2.0 * i, 0.0, 1.0);
    contacts.push_back(contact(2 * i, 2 * i + 1, force(random)));
  }
  const ForceChainFigures f = measure_force_chains(contacts, positions, 1.0);
  EXPECT_NEAR(f.tail_decay_rate, 1.0, 0.03);
  EXPECT_NEAR(f.strong_fraction, std::exp(-1.0), 0.01);
  EXPECT_EQ(f.chains, 0);  // isolated pairs: chains of two bodies only
}

// Five spheres (r = 5 mm, 2500 kg/m^3) stacked on a floor settle with the contact between the
// k-th and (k+1)-th from the top carrying k m g: 1, 2, 3, 4 m g, <f> = 2.5 m g. The two lowest
// are strong: one chain of 3 bodies (the three lowest spheres), spanning 2 diameters less the
// overlaps (within 1 %), and the largest ratio 4 / 2.5 within 0.5 %.
TEST(ForceChains, SettledColumnHasTheClosedFormForcesAndOneChainOfThree) {
  constexpr double kRadius = 0.005;
  protocol::WorldDefinition world;
  world.materials = {dem::testing::elastic_material(1.0e8), dem::testing::rigid_material()};
  world.interactions = {dem::testing::interaction(0, 0, 0.3, 0.1), dem::testing::interaction(0, 1, 0.3, 0.1)};
  for (int i = 0; i < 5; ++i)
    world.bodies.push_back(dem::testing::sphere(kRadius, 2500.0, 0, Eigen::Vector3d(0.0, 0.0, (2 * i + 1) * kRadius)));
  world.walls = {dem::testing::plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1, "floor")};
  dem::DemEngine engine(world, dem::testing::numerics());
  engine.step(static_cast<std::int64_t>(0.3 / engine.time_step()));
  const double weight = dem::testing::sphere_mass(kRadius, 2500.0) * 9.81;
  const ForceChainFigures f = measure_force_chains(engine, 2.0 * kRadius);
  EXPECT_EQ(f.contacts, 4);
  EXPECT_NEAR(f.mean_force / weight, 2.5, 0.0125);
  EXPECT_NEAR(f.largest_force_ratio, 1.6, 0.008);
  EXPECT_DOUBLE_EQ(f.strong_fraction, 0.5);
  EXPECT_EQ(f.chains, 1);
  EXPECT_EQ(f.longest_chain_bodies, 3);
  EXPECT_NEAR(f.longest_chain_span, 2.0, 0.02);
}

}  // namespace
}  // namespace shearbox::protocol
