// The DEM engine's state blob (src/dem/dem_state.cpp, core/state_fields.h): a restored engine
// continues bit for bit, mid-growth included; the size scale is data, not a rewrite of the
// model; a blob of another engine, another version or another world is refused naming what
// differs; the blob's JSON form reads back bit for bit; a committed packing saves back its own blob.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "dem_test_worlds.h"
#include "protocol/direct_shear_setup.h"
#include "scene/engine_state_json.h"
#include "scene/packing_state.h"
#include "scene/scene_error.h"
#include "scene/scene_parser.h"

namespace shearbox::dem {
namespace {

// 4 x 4 x 3 flat square clumps whose spheres form a simple cubic lattice of touching spheres
// (as dem_determinism_test.cpp's box, smaller), moving and spinning, in a box under gravity with
// friction: contacts, springs and wall contacts all hold history.
protocol::WorldDefinition clump_box() { return testing::clump_lattice_box(4, 3); }

// Grows the spheres by `rate` of their size per step, from the step hook (as the growth stage).
class Grow final : public protocol::StepHook {
 public:
  explicit Grow(double rate) : rate_(rate) {}
  bool after_step(protocol::Engine& engine) override {
    scale_ = std::min(1.0, scale_ + rate_);
    engine.set_size_scale(scale_);
    return true;
  }
  double scale_ = 0.98;

 private:
  double rate_;
};

scene::DemNumerics numerics() {
  scene::DemNumerics n = testing::numerics();
  n.time_step_fraction = 0.2;
  return n;
}

// Saved mid-growth (sizes changing inside the step, springs stretched, walls moving) and
// restored into an engine built from the world alone, the run goes on bit for bit: the same
// hash and the same blob after 300 more steps as the engine never stopped. With the adaptive
// skin too, whose skin and build step the blob holds (version 2): the same rebuilds follow.
TEST(DemState, ARestoredEngineContinuesBitForBitMidGrowth) {
  const protocol::WorldDefinition world = clump_box();
  for (const bool adaptive_skin : {false, true}) {
    SCOPED_TRACE(adaptive_skin ? "adaptive skin" : "fixed skin");
    scene::DemNumerics dem = numerics();
    dem.adaptive_skin = adaptive_skin;
    DemEngine first(world, dem);
    first.set_size_scale(0.98);  // the spheres touch from the start and press harder as they grow
    first.set_wall_velocity(0, Eigen::Vector3d(0.01, 0.0, 0.0));
    Grow grow(1e-5);
    first.step(1000, &grow);
    std::printf("[dem state] %lld contacts at the save, size scale %.3f, skin %.3f of the first's\n",
                static_cast<long long>(first.contact_statistics().contact_count), first.data().size_scale,
                first.data().skin / first.laid_out_model().skin);
    ASSERT_GT(first.contact_statistics().contact_count, 10) << "no contacts: the test would test nothing";
    if (adaptive_skin) {
      ASSERT_NE(first.data().skin, first.laid_out_model().skin) << "the skin must have moved";
    }
    const scene::EngineState saved = first.save_state();

    DemEngine second(world, dem);
    second.restore_state(saved);
    EXPECT_EQ(second.save_state(), saved) << "save after restore must give the blob restored";
    Grow grow_second = grow;
    first.step(300, &grow);
    second.step(300, &grow_second);
    EXPECT_EQ(testing::state_hash(second), testing::state_hash(first));
    EXPECT_EQ(second.save_state(), first.save_state());
    EXPECT_EQ(second.data().neighbour_builds, first.data().neighbour_builds);
    EXPECT_EQ(second.data().skin, first.data().skin);
  }
}

// An external force is state: saved, it is restored and pushes the body on bit for bit; without
// one the engine holds none (24 bytes a body) and its blob still has the zeros of version 1.
TEST(DemState, AnExternalForceIsSavedAndRestored) {
  const protocol::WorldDefinition world = clump_box();
  DemEngine pushed(world, numerics());
  EXPECT_TRUE(pushed.data().external_force.empty());
  const scene::EngineState unpushed_blob = pushed.save_state();
  DemEngine unpushed(world, numerics());
  unpushed.restore_state(unpushed_blob);
  EXPECT_TRUE(unpushed.data().external_force.empty()) << "a blob of zeros restores to none held";
  const double push = 50.0 * world.bodies[3].mass * 9.81;  // N, fifty times its weight, sideways
  pushed.set_external_force(3, {push, 0.0, 0.0});
  pushed.step(200);
  const scene::EngineState saved = pushed.save_state();
  DemEngine restored(world, numerics());
  restored.restore_state(saved);
  ASSERT_FALSE(restored.data().external_force.empty());
  pushed.step(300);
  restored.step(300);
  unpushed.step(500);
  EXPECT_EQ(testing::state_hash(restored), testing::state_hash(pushed));
  EXPECT_NE(testing::state_hash(unpushed), testing::state_hash(pushed)) << "the push must have changed the run";
}

// Without friction there is no tangential history: the engine holds no springs (24 bytes a
// candidate contact), its blob has the zero springs of version 1, and a restored run goes on bit
// for bit.
TEST(DemState, AFrictionlessSceneHoldsNoSpringsAndResumesBitForBit) {
  protocol::WorldDefinition world = clump_box();
  for (auto& interaction : world.interactions) interaction.friction = 0.0;
  DemEngine first(world, numerics());
  first.step(600);
  ASSERT_GT(first.contact_statistics().contact_count, 10) << "no contacts: the test would test nothing";
  auto holds_no_pair_spring = [](const DemData& data) { return data.pair_springs.empty(); };
  EXPECT_TRUE(holds_no_pair_spring(first.data()));
  EXPECT_TRUE(first.data().wall_contact_spring.empty());
  const scene::EngineState saved = first.save_state();
  DemEngine second(world, numerics());
  second.restore_state(saved);
  EXPECT_EQ(second.save_state(), saved);
  first.step(300);
  second.step(300);
  EXPECT_EQ(testing::state_hash(second), testing::state_hash(first));
  EXPECT_TRUE(holds_no_pair_spring(second.data()));
}

// The growth scale is data: the model keeps the defined sizes, and the spheres the engine shows
// (and collides) are the defined ones times the scale.
TEST(DemState, TheSizeScaleIsDataAndLeavesTheModelAlone) {
  const protocol::WorldDefinition world = clump_box();
  DemEngine engine(world, numerics());
  const std::vector<double> defined = engine.model().sphere_radius;
  // model() is in input order (a copy made from the laid-out model): the world's radii, in order.
  std::vector<double> world_radii;
  for (const auto& body : world.bodies)
    for (std::size_t s = 0; s < body.sphere_count(); ++s) world_radii.push_back(body.sphere_radius(s));
  EXPECT_EQ(defined, world_radii);
  engine.set_size_scale(0.5);
  engine.step(10);
  EXPECT_EQ(engine.model().sphere_radius, defined);
  EXPECT_EQ(engine.data().size_scale, 0.5);
  std::vector<protocol::SphereView> spheres;
  engine.collect_spheres(spheres);
  ASSERT_EQ(spheres.size(), defined.size());
  for (std::size_t s = 0; s < defined.size(); ++s) EXPECT_EQ(spheres[s].radius, 0.5 * defined[s]);
}

void expect_refused(DemEngine& engine, const scene::EngineState& state, const std::string& words) {
  const std::uint64_t before = testing::state_hash(engine);
  try {
    engine.restore_state(state);
    FAIL() << "restored a blob that should be refused (" << words << ")";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
  EXPECT_EQ(testing::state_hash(engine), before) << "a refused blob must leave the engine as it was";
}

TEST(DemState, ABlobOfAnotherEngineVersionOrWorldIsRefused) {
  const protocol::WorldDefinition world = clump_box();
  DemEngine engine(world, numerics());
  engine.step(20);
  const scene::EngineState good = engine.save_state();
  DemEngine other(world, numerics());

  scene::EngineState bullet = good;
  bullet.engine = "bullet";
  expect_refused(other, bullet, "written by the 'bullet' engine");

  scene::EngineState newer = good;
  newer.version = 3;
  expect_refused(other, newer, "version 3");

  scene::EngineState missing = good;
  std::erase_if(missing.reals, [](const auto& field) { return field.name == "position"; });
  expect_refused(other, missing, "field 'position' is missing");

  scene::EngineState unknown = good;
  unknown.integers.push_back({"warm_start", {1}});
  expect_refused(other, unknown, "field 'warm_start' is not one of this engine's");

  protocol::WorldDefinition smaller = world;
  smaller.bodies.pop_back();
  DemEngine fewer(smaller, numerics());
  expect_refused(fewer, good, "another world");
}

// The JSON form reads back to the same blob, bit for bit; a real in an integer field is refused.
TEST(DemState, TheBlobsJsonReadsBackBitForBit) {
  DemEngine engine(clump_box(), numerics());
  engine.step(50);
  const scene::EngineState state = engine.save_state();
  const scene::Json json = scene::engine_state_json(state);
  scene::IssueList issues;
  const scene::Json parsed = scene::Json::parse(json.dump());
  EXPECT_EQ(scene::read_engine_state(scene::ValueReader(&parsed, "/engine", issues)), state);
  EXPECT_TRUE(issues.empty());

  scene::Json broken = parsed;
  broken["integers"]["steps"][0] = 50.5;
  scene::IssueList broken_issues;
  scene::read_engine_state(scene::ValueReader(&broken, "/engine", broken_issues));
  ASSERT_FALSE(broken_issues.empty());
  EXPECT_EQ(broken_issues.issues()[0].pointer, "/engine/integers/steps");
}

// A committed packing (results/compare/quick: saved after loading by the engine of 16 December,
// whose slots stored their overlaps and torques) restores into today's engine, which derives
// those fields instead, and saves back the same blob bit for bit: the derived overlaps and
// torques are the ones the force loop stored.
TEST(DemState, ACommittedPackingSavesBackItsOwnBlob) {
  const scene::SceneSpec scene = scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/quick.json");
  const scene::PackingState packing =
      scene::load_packing_state(SHEARBOX_SOURCE_DIR "/results/compare/quick/packing.json");
  ASSERT_TRUE(packing.engine.has_value());
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, &packing);
  DemEngine engine(world.built, scene.numerics.dem);
  engine.restore_state(*packing.engine);
  ASSERT_GT(engine.contact_statistics().contact_count, 100) << "a loaded packing has contacts";
  ASSERT_EQ(packing.engine->version, 1) << "the committed packing is a version 1 blob";
  // Version 2 adds the lists' skin (the scene's, for a version 1 blob) and build step (unknown in
  // version 1: the step the blob was made at); without them, the committed blob bit for bit.
  scene::EngineState saved = engine.save_state();
  EXPECT_EQ(saved.version, 2);
  const auto skin = std::find_if(saved.reals.begin(), saved.reals.end(), [](const auto& f) { return f.name == "skin"; });
  const auto built_at =
      std::find_if(saved.integers.begin(), saved.integers.end(), [](const auto& f) { return f.name == "steps_at_build"; });
  ASSERT_TRUE(skin != saved.reals.end() && built_at != saved.integers.end());
  EXPECT_EQ(skin->values, std::vector<double>{engine.laid_out_model().skin});
  EXPECT_EQ(built_at->values, std::vector<std::int64_t>{engine.steps_taken()});
  saved.reals.erase(skin);
  saved.integers.erase(built_at);
  saved.version = 1;
  EXPECT_EQ(saved, *packing.engine);
}

// A state file of the previous format (version 1: the DEM's fixed layout) is refused naming the
// version, not misread.
TEST(PackingState, AVersionOneStateFileIsRefusedNamingTheVersion) {
  const std::string v1 = R"({"format": "shearbox-state", "version": 1, "plate": {"z": 0.0, "velocity": 0.0},
                             "bodies": []})";
  try {
    scene::parse_packing_state(v1);
    FAIL() << "a version 1 state file was read";
  } catch (const scene::SceneError& error) {
    EXPECT_NE(std::string(error.what()).find("/version"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("got 1"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace shearbox::dem
