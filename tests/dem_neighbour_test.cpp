// The Verlet neighbour lists against brute force: on a moving random packing of spheres and
// clumps in a box, every touching pair (and every sphere touching a wall) is in the lists at
// every step, a rebuilt list is exactly the brute-force one, and the contact forces do not depend
// on the skin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <utility>

#include "dem/neighbour_list.h"
#include "dem_test_worlds.h"

namespace shearbox::dem {
namespace {

constexpr double kSize = 0.01;  // m: the clumps' D, the spheres' mean diameter

// 6 x 6 x 6 bodies cycling sphere / pair clump (exact mass properties) / asymmetric triplet
// (voxels) on a lattice of 1.6 D (dense: the pairs' bounding spheres are 1.6 D across) with
// random turns and velocities of up to 0.5 m/s, e = 0.8, mu = 0.3, inside a box, under a
// gravity of 20 g that collapses it into a dense pile within the first 1500 steps.
protocol::WorldDefinition moving_packing(int per_side = 6) {
  protocol::WorldDefinition world;
  world.gravity = {0.0, 0.0, -20.0 * 9.81};
  world.materials = {testing::elastic_material(1.0e7), testing::rigid_material()};
  world.interactions = {testing::interaction(0, 0, 0.3, 0.8), testing::interaction(0, 1, 0.3, 0.8)};
  const std::vector<protocol::BodyDefinition> kinds = {
      testing::sphere(0.5 * kSize, 2500.0, 0, Eigen::Vector3d::Zero()),
      testing::clump(clump::pair_template(0.4), kSize, 2500.0, 0, Eigen::Vector3d::Zero(),
                     Eigen::Quaterniond::Identity(), scene::MassPropertiesMethod::exact),
      testing::clump(testing::asymmetric_triplet_template(), kSize, 2500.0, 0, Eigen::Vector3d::Zero())};
  testing::LatticeOptions lattice;
  lattice.nx = lattice.ny = lattice.nz = per_side;
  lattice.spacing = 1.6 * kSize;
  lattice.low = Eigen::Vector3d::Constant(0.8 * kSize);
  lattice.jitter = 0.02 * kSize;
  lattice.speed = 0.5;
  lattice.spin = 20.0;
  lattice.seed = 11;
  testing::add_lattice(world.bodies, kinds, lattice);
  testing::add_box(world.walls, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1.6 * per_side * kSize), 1);
  return world;
}

// A fixed skin of `skin` smallest radii (the adaptive one's test turns adaptive_skin on).
scene::DemNumerics packing_numerics(double skin) {
  scene::DemNumerics n = testing::numerics();
  n.time_step_fraction = 0.3;
  n.neighbour_skin = skin;
  n.adaptive_skin = false;
  return n;
}

// Touching pairs by brute force (brute_force_pairs gives those within r_a + r_b + skin).
std::vector<std::pair<int, int>> touching_pairs(const DemEngine& engine) {
  const DemModel& model = engine.laid_out_model();
  const DemData& data = engine.data();
  std::vector<std::pair<int, int>> touching;
  for (const auto& [a, b] : brute_force_pairs(model, data)) {
    const double reach = model.sphere_radius[a] + model.sphere_radius[b];
    if ((data.sphere_position[a] - data.sphere_position[b]).squaredNorm() < reach * reach) touching.emplace_back(a, b);
  }
  return touching;
}

// The largest difference of two engines' body forces (N) and torques (/ kSize) over the bodies
// in input order (the two lay their bodies out at different rebuilds); `largest` takes the
// largest force of `reference`.
double worst_body_difference(const DemEngine& reference, const DemEngine& other, double& largest) {
  double worst = 0.0;
  for (std::size_t b = 0; b < reference.data().force.size(); ++b) {
    const auto r = static_cast<std::size_t>(reference.data().body_slot[b]);
    const auto o = static_cast<std::size_t>(other.data().body_slot[b]);
    largest = std::max(largest, reference.data().force[r].norm());
    worst = std::max(worst, (reference.data().force[r] - other.data().force[o]).norm());
    worst = std::max(worst, (reference.data().torque[r] - other.data().torque[o]).norm() / kSize);
  }
  return worst;
}

// The pair slots of the lists as (smaller, larger) slot: the form touching_pairs gives.
std::set<std::pair<int, int>> listed_pairs(const DemData& data) {
  std::set<std::pair<int, int>> listed;
  for (const auto& slot : data.pairs) listed.emplace(std::min(slot.a, slot.b), std::max(slot.a, slot.b));
  return listed;
}

constexpr int kCollapseSteps = 1500;

// Every step of 600, after the collapse: the touching pairs are a subset of data().pairs; whenever the lists were
// rebuilt in the step, data().pairs is exactly brute_force_pairs (same pairs of slots, same order by
// (min, max) slot; a slot's side a is the sphere of the smaller input index);
// every sphere touching a wall has a wall slot. No tolerance: these are set relations.
TEST(DemNeighbourList, ContainsEveryTouchingPairAndEqualsBruteForceWhenRebuilt) {
  DemEngine engine(moving_packing(), packing_numerics(0.5));
  const DemModel& model = engine.laid_out_model();  // slot order, as data()
  const DemData& data = engine.data();
  engine.step(kCollapseSteps);
  std::int64_t builds = data.neighbour_builds;
  std::int64_t rebuild_checks = 0;
  std::size_t most_touching = 0;
  std::size_t most_wall_touching = 0;
  for (int step = 0; step < 600; ++step) {
    engine.step(1);
    const std::set<std::pair<int, int>> listed = listed_pairs(data);
    const auto touching = touching_pairs(engine);
    most_touching = std::max(most_touching, touching.size());
    for (const auto& pair : touching)
      ASSERT_TRUE(listed.count(pair)) << "step " << step << ": touching pair (" << pair.first << ", " << pair.second
                                      << ") missing from the Verlet list";
    if (data.neighbour_builds != builds) {
      builds = data.neighbour_builds;
      ++rebuild_checks;
      const auto brute = brute_force_pairs(model, data);
      ASSERT_EQ(brute.size(), data.pairs.size()) << "step " << step;
      for (std::size_t p = 0; p < brute.size(); ++p) {
        const ContactSlot& slot = data.pairs[p];
        ASSERT_EQ(brute[p], std::make_pair(std::min(slot.a, slot.b), std::max(slot.a, slot.b)))
            << "step " << step << ", slot " << p;
        ASSERT_LT(data.sphere_id[slot.a], data.sphere_id[slot.b]) << "step " << step << ", slot " << p;
      }
    }
    std::set<std::pair<int, int>> wall_listed;
    for (const auto& slot : data.wall_contacts) wall_listed.emplace(slot.a, slot.b);
    std::size_t wall_touching = 0;
    for (int s = 0; s < static_cast<int>(model.sphere_count()); ++s)
      for (int w = 0; w < static_cast<int>(model.wall_count()); ++w) {
        WallProximity proximity;
        if (!wall_proximity(model.wall_geometry[w], data.sphere_position[s] - data.wall_point[w],
                            model.sphere_radius[s], proximity))
          continue;
        ++wall_touching;
        ASSERT_TRUE(wall_listed.count({w, s})) << "step " << step << ": sphere " << s << " touches wall " << w
                                               << " but has no wall slot";
      }
    most_wall_touching = std::max(most_wall_touching, wall_touching);
  }
  std::printf("[neighbours] time step %.3e s; %lld spheres, %lld rebuilds in 2100 steps (%lld compared with brute force); "
              "up to %zu touching pairs and %zu sphere-wall contacts at a step\n",
              engine.time_step(), static_cast<long long>(model.sphere_count()),
              static_cast<long long>(data.neighbour_builds),
              static_cast<long long>(rebuild_checks), most_touching, most_wall_touching);
  EXPECT_GE(rebuild_checks, 5) << "the packing must move enough for several rebuilds";
  EXPECT_GT(most_touching, 50u) << "the packing must be dense enough to have contacts";
}

// 600 spheres of radii 0.15-0.75 D at random in a cube of 9 D, and one sphere 40 D away along the
// diagonal. The grid keeps to 8 cells a sphere (4835 here), so its cells of 1.58 D double once, to
// 3.15 D: the cloud spans three cells a side, and each row of three cells holds dozens of spheres
// of many sizes. The lists built at construction are brute force's, slot for slot.
TEST(DemNeighbourList, ACloudOfManySizesWithAFarSphereListsWhatBruteForceDoes) {
  protocol::WorldDefinition world;
  world.gravity = Eigen::Vector3d::Zero();
  world.materials = {testing::elastic_material(1.0e7)};
  world.interactions = {testing::interaction(0, 0, 0.3, 0.8)};
  std::mt19937 random(5);
  std::uniform_real_distribution<double> place(0.0, 9.0 * kSize);
  std::uniform_real_distribution<double> radius(0.15 * kSize, 0.75 * kSize);
  for (int i = 0; i < 600; ++i) {
    const double r = radius(random);
    world.bodies.push_back(testing::sphere(r, 2500.0, 0, {place(random), place(random), place(random)}));
  }
  world.bodies.push_back(testing::sphere(0.5 * kSize, 2500.0, 0, Eigen::Vector3d::Constant(40.0 * kSize)));
  const DemEngine engine(world, packing_numerics(0.5));
  const DemData& data = engine.data();
  const auto brute = brute_force_pairs(engine.laid_out_model(), data);
  ASSERT_GT(brute.size(), 600u) << "the cloud must hold many candidates, or the test tests little";
  ASSERT_EQ(brute.size(), data.pairs.size());
  for (std::size_t p = 0; p < brute.size(); ++p) {
    const ContactSlot& slot = data.pairs[p];
    ASSERT_EQ(brute[p], std::make_pair(std::min(slot.a, slot.b), std::max(slot.a, slot.b))) << "slot " << p;
  }
  std::printf("[neighbours] a cloud of 601 spheres of many sizes: %zu candidate pairs, all brute force's\n",
              brute.size());
}

// The same slots in the same order, each touching alike; else the first that differs.
::testing::AssertionResult same_slots(const std::vector<ContactSlot>& one, const std::vector<std::uint8_t>& one_touching,
                                      const std::vector<ContactSlot>& two, const std::vector<std::uint8_t>& two_touching) {
  if (one.size() != two.size())
    return ::testing::AssertionFailure() << one.size() << " slots against " << two.size();
  for (std::size_t k = 0; k < one.size(); ++k)
    if (one[k].a != two[k].a || one[k].b != two[k].b || one_touching[k] != two_touching[k])
      return ::testing::AssertionFailure() << "slot " << k << ": (" << one[k].a << ", " << one[k].b << ", touching "
                                           << int{one_touching[k]} << ") against (" << two[k].a << ", " << two[k].b
                                           << ", touching " << int{two_touching[k]} << ")";
  return ::testing::AssertionSuccess();
}

// A step's team shares a rebuild's candidate search, pairs and walls (neighbour_list.h); each
// thread keeps its rows apart and the finish joins them in sphere order, so the lists must be
// those of one thread: the moving packing at 7 x 7 x 7 bodies (over 512 spheres, so that two
// threads are used), stepped side by side on one thread and on two, the same pair and wall
// slots, spheres, springs and outputs after every step through the collapse and 300 steps more,
// and the same rebuilds, while the team's shares of the drift, the pair loop and the gather
// follow its threads' times (team_shares.h).
TEST(DemNeighbourList, ATeamOfTwoBuildsTheListsOfOneThread) {
  DemEngine alone(moving_packing(7), packing_numerics(0.5));
  DemEngine team(moving_packing(7), packing_numerics(0.5));
  ASSERT_GT(alone.sphere_count(), 512);
  alone.set_threads(1);
  team.set_threads(2);
  const DemData& one = alone.data();
  const DemData& two = team.data();
  for (int step = 0; step < kCollapseSteps + 300; ++step) {
    alone.step(1);
    team.step(1);
    ASSERT_EQ(team.team_size(), 2) << "the runtime gave fewer threads: the test would test nothing";
    ASSERT_EQ(one.neighbour_builds, two.neighbour_builds) << "step " << step;
    const testing::PairSlotStates one_states = testing::pair_slot_states(one);
    const testing::PairSlotStates two_states = testing::pair_slot_states(two);
    ASSERT_TRUE(same_slots(one.pairs, one_states.touching, two.pairs, two_states.touching)) << "pairs, step " << step;
    ASSERT_EQ(one_states.spring, two_states.spring) << "step " << step;
    ASSERT_EQ(one_states.force, two_states.force) << "step " << step;
    ASSERT_EQ(one.sphere_pair_entries, two.sphere_pair_entries) << "step " << step;
    // The wall candidates are searched by the team too.
    ASSERT_EQ(one.sphere_wall_start, two.sphere_wall_start) << "step " << step;
    ASSERT_TRUE(same_slots(one.wall_contacts, one.wall_contact_touching, two.wall_contacts, two.wall_contact_touching))
        << "walls, step " << step;
    ASSERT_EQ(one.position, two.position) << "step " << step;
  }
  std::printf("[neighbours] %lld spheres on 1 and 2 threads: %lld builds, %zu candidate pairs at the end; thread 0's "
              "shares of the drift %.4f, the pair loop %.4f and the gather %.4f\n",
              static_cast<long long>(alone.sphere_count()), static_cast<long long>(one.neighbour_builds),
              one.pairs.size(), two.drift_shares.share(0), two.pair_shares.share(0), two.body_shares.share(0));
  // The shares follow the threads' clocks (team_shares.h), which never tick exactly alike: the
  // team ran on unequal shares, which must change no bit.
  EXPECT_NE(two.drift_shares.share(0), 0.5);
  EXPECT_NE(two.pair_shares.share(0), 0.5);
  EXPECT_NE(two.body_shares.share(0), 0.5);
  EXPECT_GE(one.neighbour_builds, 5) << "the packing must rebuild several times, or the test tests little";
}

// Over the collapse and 500 steps more (2000), every step: the skin only decides which pairs are candidates; the touching ones, their order in each
// sphere's gather and their springs are the same, so a run with a skin of 4 radii must give the
// same forces as the default 0.5: required bitwise or within 1e-12 of the largest force; the
// measured difference is printed (0 means bitwise).
TEST(DemNeighbourList, ForcesDoNotDependOnTheSkin) {
  DemEngine normal(moving_packing(), packing_numerics(0.5));
  DemEngine wide(moving_packing(), packing_numerics(4.0));
  ASSERT_EQ(normal.time_step(), wide.time_step());
  double worst = 0.0;
  double largest = 0.0;
  for (int step = 0; step < kCollapseSteps + 500; ++step) {
    normal.step(1);
    wide.step(1);
    worst = std::max(worst, worst_body_difference(normal, wide, largest));
  }
  std::printf("[neighbours] skin 0.5 vs 4.0: %lld vs %lld rebuilds, largest force %.3e N, worst difference %.3e "
              "(%s); state hashes %016llx vs %016llx\n",
              static_cast<long long>(normal.info().neighbour_rebuilds),
              static_cast<long long>(wide.info().neighbour_rebuilds), largest, worst, worst == 0.0 ? "bitwise" : "not bitwise",
              static_cast<unsigned long long>(testing::state_hash(normal)),
              static_cast<unsigned long long>(testing::state_hash(wide)));
  EXPECT_LT(normal.info().neighbour_rebuilds, (kCollapseSteps + 500) / 2) << "the default skin must not rebuild every step";
  EXPECT_GT(normal.contact_statistics().contact_count, 100);
  EXPECT_LE(worst, 1e-12 * largest);
}

// The adaptive skin (neighbour_list.h, neighbour_rebuild_due) on the collapsing packing and then its bed: it
// grows while the bodies fall (the lists expire often), shrinks once the bed is still (the extra
// candidates cost more than the rebuilds), never misses a touching pair, and no force changes.
TEST(DemNeighbourList, AnAdaptiveSkinGrowsInTheFallShrinksOnTheBedAndChangesNoForce) {
  scene::DemNumerics adaptive_numerics = packing_numerics(0.5);
  adaptive_numerics.adaptive_skin = true;
  DemEngine fixed(moving_packing(), packing_numerics(0.5));
  DemEngine adaptive(moving_packing(), adaptive_numerics);
  const double first_skin = adaptive.laid_out_model().skin;
  double largest_skin = first_skin;
  double worst = 0.0;
  double largest = 0.0;
  std::int64_t missed = 0;
  std::int64_t fall_rebuilds[2] = {0, 0};  // fixed, adaptive: over the collapse
  constexpr int kSteps = 4000;
  for (int step = 0; step < kSteps; ++step) {
    fixed.step(1);
    adaptive.step(1);
    largest_skin = std::max(largest_skin, adaptive.data().skin);
    if (step + 1 == kCollapseSteps)
      fall_rebuilds[0] = fixed.info().neighbour_rebuilds, fall_rebuilds[1] = adaptive.info().neighbour_rebuilds;
    worst = std::max(worst, worst_body_difference(fixed, adaptive, largest));
    if (step % 10 == 0) {  // brute force on every tenth step (250 thousand pairs a test)
      const std::set<std::pair<int, int>> listed = listed_pairs(adaptive.data());
      for (const auto& pair : touching_pairs(adaptive)) missed += listed.count(pair) == 0;
    }
  }
  std::printf("[neighbours] adaptive skin: largest %.2f, last %.2f of the first; rebuilds %lld against %lld "
              "(collapse %lld against %lld); candidates %zu against %zu; worst difference %.3e of %.3e N\n",
              largest_skin / first_skin, adaptive.data().skin / first_skin,
              static_cast<long long>(adaptive.info().neighbour_rebuilds),
              static_cast<long long>(fixed.info().neighbour_rebuilds), static_cast<long long>(fall_rebuilds[1]),
              static_cast<long long>(fall_rebuilds[0]), adaptive.data().pairs.size(), fixed.data().pairs.size(), worst,
              largest);
  EXPECT_EQ(missed, 0) << "every touching pair is a candidate";
  EXPECT_EQ(worst, 0.0) << "the same forces and torques, bit for bit";
  EXPECT_GE(largest_skin, 2.0 * first_skin) << "the falling bodies expire the lists of skin 0.5 every few steps";
  EXPECT_LT(2 * fall_rebuilds[1], fall_rebuilds[0]);
  EXPECT_LT(adaptive.data().skin, first_skin) << "a bed at rest sheds candidates";
  EXPECT_LT(adaptive.data().pairs.size(), fixed.data().pairs.size());
  EXPECT_GE(adaptive.data().skin, 0.1 / 0.5 * first_skin) << "no lower than 0.1 of the smallest radius";
}

// A sphere beside a panel's rim and just behind its plane touches nothing (a panel is one-sided),
// but rising 0.1 r (less than half the skin, so no rebuild is due) brings it in front of the
// plane, where it touches the rim. The candidate test must list it at the build before, or the
// contact is missed until the next rebuild (the defect seen on the upper box's flange at the gap).
// The sphere starts at u = L + 0.9 r, height -0.1 r, and rises along the normal at 0.5 m/s
// without gravity; at the first step it touches the panel, it has a wall slot.
TEST(DemNeighbourList, ListsASphereBehindAndBesideAPanelBeforeItRisesPastThePlane) {
  constexpr double kRadius = 0.5 * kSize;
  constexpr double kHalfLength = 2.0 * kSize;
  protocol::WorldDefinition world;
  world.gravity = Eigen::Vector3d::Zero();
  world.materials = {testing::elastic_material(1.0e7), testing::rigid_material()};
  world.interactions = {testing::interaction(0, 1, 0.3, 0.8)};
  protocol::WallDefinition panel = testing::plane_wall(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1, "panel");
  panel.shape = protocol::WallShape::panel;
  panel.axis_u = Eigen::Vector3d::UnitX();
  panel.half_length_u = panel.half_length_v = kHalfLength;
  world.walls = {panel};
  protocol::BodyDefinition sphere =
      testing::sphere(kRadius, 2500.0, 0, Eigen::Vector3d(kHalfLength + 0.9 * kRadius, 0.0, -0.1 * kRadius));
  sphere.velocity = Eigen::Vector3d(0.0, 0.0, 0.5);
  world.bodies = {sphere};
  DemEngine engine(world, packing_numerics(0.5));
  const DemModel& model = engine.model();
  const DemData& data = engine.data();
  int touching_steps = 0;
  for (int step = 0; step < 5000 && touching_steps == 0; ++step) {
    engine.step(1);
    WallProximity proximity;
    if (!wall_proximity(model.wall_geometry[0], data.sphere_position[0] - data.wall_point[0], kRadius, proximity))
      continue;
    ++touching_steps;
    ASSERT_EQ(data.wall_contacts.size(), 1u) << "step " << step << ": the sphere touches the panel unlisted";
    EXPECT_TRUE(data.wall_contact_touching[0]) << "step " << step;
  }
  EXPECT_EQ(touching_steps, 1) << "the sphere must reach the panel's face within 5000 steps";
  EXPECT_EQ(data.neighbour_builds, 1) << "the rise past the plane must not trigger a rebuild, or it tests nothing";
}

// The rebuild test bounds how far two spheres have closed on each other by the two largest
// moves since the build: one sphere travelling alone at 0.5 m/s keeps the lists for 0.75 skin
// (twice the largest move, the test before, rebuilt at 0.5 skin) and rebuilds once it has moved
// the skin. Two spheres heading for each other, listed apart by 1.1 skin at the build, close the
// skin when each has moved half of it: they are rebuilt into the list before they touch, and
// their contact then pushes them apart.
TEST(DemNeighbourList, RebuildsWhenTheTwoLargestMovesReachTheSkinNotTwiceTheLargest) {
  constexpr double kRadius = 0.5 * kSize;
  constexpr double kSpeed = 0.5;  // m/s
  protocol::WorldDefinition world;
  world.gravity = Eigen::Vector3d::Zero();
  world.materials = {testing::elastic_material(1.0e7)};
  world.interactions = {testing::interaction(0, 0, 0.3, 0.8)};
  protocol::BodyDefinition mover = testing::sphere(kRadius, 2500.0, 0, Eigen::Vector3d::Zero());
  mover.velocity = Eigen::Vector3d(kSpeed, 0.0, 0.0);
  world.bodies = {mover, testing::sphere(kRadius, 2500.0, 0, Eigen::Vector3d(0.0, 10.0 * kSize, 0.0))};
  {
    DemEngine engine(world, packing_numerics(0.5));
    const double skin = engine.model().skin;
    const double travel_per_step = kSpeed * engine.time_step();
    engine.step(static_cast<std::int64_t>(0.75 * skin / travel_per_step));
    EXPECT_EQ(engine.data().neighbour_builds, 1) << "one sphere moving 0.75 skin cannot close the skin of any pair";
    engine.step(static_cast<std::int64_t>(0.3 * skin / travel_per_step) + 1);
    EXPECT_EQ(engine.data().neighbour_builds, 2) << "a sphere moved past the skin: the lists must be rebuilt";
  }
  // Head-on: the gap at the build is 1.1 skin beyond r_a + r_b (not listed).
  DemEngine probe(world, packing_numerics(0.5));
  const double gap = 1.1 * probe.model().skin;
  protocol::BodyDefinition left = testing::sphere(kRadius, 2500.0, 0, Eigen::Vector3d::Zero());
  protocol::BodyDefinition right =
      testing::sphere(kRadius, 2500.0, 0, Eigen::Vector3d(2.0 * kRadius + gap, 0.0, 0.0));
  left.velocity = Eigen::Vector3d(kSpeed, 0.0, 0.0);
  right.velocity = Eigen::Vector3d(-kSpeed, 0.0, 0.0);
  world.bodies = {left, right};
  DemEngine engine(world, packing_numerics(0.5));
  ASSERT_TRUE(engine.data().pairs.empty()) << "the spheres must start out of the list, or this tests nothing";
  bool touched = false;
  for (int step = 0; step < 20000 && !touched; ++step) {
    engine.step(1);
    const double distance = (engine.data().sphere_position[1] - engine.data().sphere_position[0]).norm();
    if (distance >= 2.0 * kRadius) continue;
    touched = true;
    ASSERT_EQ(engine.data().pairs.size(), 1u) << "step " << step << ": the spheres touch unlisted";
    EXPECT_TRUE(pair_in_contact(engine.data(), 0)) << "step " << step;
  }
  ASSERT_TRUE(touched) << "the spheres must meet within 20000 steps";
  engine.step(2000);
  EXPECT_LT(engine.bodies().velocity[0].x(), 0.0) << "the contact must have pushed the left sphere back";
}

}  // namespace
}  // namespace shearbox::dem
