// The gather's row masks (dem/touching_rows.h): each sphere's mask names exactly the entries of
// its CSR row in contact, through a run where contacts form and break, and a row too long for a
// mask is gathered whole.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "dem/dem_engine.h"
#include "dem/touching_rows.h"
#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

// Over 1500 steps of a lattice of clumps thrown about in a box (clump_lattice_box: random
// velocities and spins, contacts made and broken, rebuilds), after every step: bit k of every
// masked row is set exactly when entry k's slot is in contact. Both changes must happen, or the
// test proves nothing.
TEST(TouchingRows, EveryMaskNamesTheRowsEntriesInContact) {
  DemEngine engine(testing::clump_lattice_box(4, 3), testing::numerics());
  testing::ContactChanges changes;
  std::int64_t checked_bits = 0;
  for (int step = 0; step < 1500; ++step) {
    engine.step(1);
    const DemData& d = engine.data();
    ASSERT_EQ(d.sphere_pair_touching.size(), d.sphere_pair_start.size() - 1);
    for (std::size_t s = 0; s + 1 < d.sphere_pair_start.size(); ++s) {
      const auto sphere = static_cast<std::int32_t>(s);
      if (!row_is_masked(d, sphere)) continue;
      const std::int32_t start = d.sphere_pair_start[s];
      const std::int32_t length = d.sphere_pair_start[s + 1] - start;
      for (std::int32_t k = 0; k < length; ++k) {
        const std::int32_t entry = d.sphere_pair_entries[static_cast<std::size_t>(start + k)];
        const bool touching = pair_in_contact(d, entry >= 0 ? entry : ~entry);
        ASSERT_EQ(((d.sphere_pair_touching[s] >> k) & 1u) != 0, touching)
            << "step " << step << ", sphere slot " << s << ", entry " << k;
        ++checked_bits;
      }
      if (length < 64) {
        ASSERT_EQ(d.sphere_pair_touching[s] >> length, 0u) << "bits beyond the row, sphere slot " << s;
      }
    }
    changes.observe(d);
  }
  std::printf("[touching rows] %lld bits checked; %lld contacts made and %lld broken within a list\n",
              static_cast<long long>(checked_bits), static_cast<long long>(changes.made),
              static_cast<long long>(changes.broken));
  EXPECT_GT(changes.made, 0);
  EXPECT_GT(changes.broken, 0);
  EXPECT_GE(engine.info().neighbour_rebuilds, 2);
}

// A sphere of 1 cm radius capped by 150 spheres of 1 mm pressed into its upper half: its row
// holds more entries than a mask has bits, so it is gathered whole. Without gravity or walls the
// forces are the contacts' alone: the large sphere's must balance the small ones' (Newton's third
// law, to 1e-12 of the sum of their magnitudes), and it is pushed down.
TEST(TouchingRows, ARowLongerThanAMaskIsGatheredWhole) {
  const double large = 0.01;
  const double small = 0.001;
  protocol::WorldDefinition world;
  world.gravity.setZero();
  world.materials = {testing::elastic_material()};
  world.interactions = {testing::interaction(0, 0, 0.5, 0.5)};
  world.bodies.push_back(testing::sphere(large, 2500.0, 0, Eigen::Vector3d::Zero()));
  constexpr int kSmall = 150;
  for (int n = 0; n < kSmall; ++n) {
    // A Fibonacci lattice on the upper hemisphere, each sphere overlapping the large one by 5 % of r.
    const double z = 1.0 - (n + 0.5) / kSmall;
    const double ring = std::sqrt(1.0 - z * z);
    const double turn = n * std::numbers::pi * (3.0 - std::sqrt(5.0));
    const Eigen::Vector3d direction(ring * std::cos(turn), ring * std::sin(turn), z);
    world.bodies.push_back(testing::sphere(small, 2500.0, 0, (large + 0.95 * small) * direction));
  }
  DemEngine engine(world, testing::numerics());
  engine.step(1);
  const DemData& d = engine.data();
  const auto large_slot = d.sphere_slot[0];
  ASSERT_GT(d.sphere_pair_start[large_slot + 1] - d.sphere_pair_start[large_slot], kMaskedRowLength)
      << "the large sphere's row must be too long for a mask";
  ASSERT_FALSE(row_is_masked(d, large_slot));
  Eigen::Vector3d on_small = Eigen::Vector3d::Zero();
  double magnitudes = 0.0;
  for (std::size_t b = 1; b < world.bodies.size(); ++b) {
    const Eigen::Vector3d& f = d.force[static_cast<std::size_t>(d.body_slot[b])];
    on_small += f;
    magnitudes += f.norm();
  }
  const Eigen::Vector3d& on_large = d.force[static_cast<std::size_t>(d.body_slot[0])];
  EXPECT_LT((on_large + on_small).norm(), 1e-12 * magnitudes)
      << "large " << on_large.transpose() << " N, small " << on_small.transpose() << " N";
  EXPECT_LT(on_large.z(), -0.5 * magnitudes / kSmall) << "the cap pushes the large sphere down";
  EXPECT_GE(engine.contact_statistics().particle_contact_count, kSmall);  // and where two small ones touch
}

}  // namespace
}  // namespace shearbox::dem
