// Packing by pouring (protocol.packing "pour"): the scene keys, the pour column's walls, and a
// pour run of the tiny scene through the three stages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/dem_engine.h"
#include "protocol/direct_shear_setup.h"
#include "scene/scene_error.h"
#include "scene/scene_parser.h"
#include "tiny_scene_figures.h"

namespace shearbox {
namespace {

const std::string kTinyScene = SHEARBOX_SOURCE_DIR "/scenes/tiny.json";

scene::SceneSpec tiny(const std::vector<scene::Override>& overrides = {}) {
  return scene::load_scene(kTinyScene, overrides);
}

// Every issue of the tiny scene with `overrides`, as "POINTER: REASON" lines.
std::vector<std::string> issue_texts(const std::vector<scene::Override>& overrides) {
  try {
    tiny(overrides);
  } catch (const scene::SceneError& error) {
    std::vector<std::string> texts;
    for (const auto& issue : error.issues()) texts.push_back(issue.text());
    return texts;
  }
  ADD_FAILURE() << "the scene was accepted";
  return {};
}

// Expects an issue at exactly `pointer` whose reason contains `reason`.
void expect_issue(const std::vector<scene::Override>& overrides, const std::string& pointer,
                  const std::string& reason) {
  const auto texts = issue_texts(overrides);
  const std::string prefix = pointer + ": ";
  bool found = false;
  std::string all;
  for (const auto& text : texts) {
    found = found || (text.starts_with(prefix) && text.find(reason) != std::string::npos);
    all += "\n  " + text;
  }
  EXPECT_TRUE(found) << "expected \"" << prefix << "..." << reason << "...\" among:" << all;
}

TEST(PourScene, DefaultPackingIsGrowth) {
  const scene::SceneSpec scene = tiny();
  EXPECT_EQ(scene.protocol.packing, scene::PackingMethod::growth);
  EXPECT_EQ(scene.protocol.pour, scene::PourStage{});
  const std::string printed = scene::print_scene(scene);
  EXPECT_NE(printed.find("\"packing\": \"growth\""), std::string::npos);
  EXPECT_EQ(printed.find("\"pour\""), std::string::npos) << "a growth scene prints no pour block";
  EXPECT_EQ(scene::parse_scene(printed), scene);
}

TEST(PourScene, DefaultsAndRoundTrip) {
  const scene::SceneSpec scene = tiny({{"/protocol/packing", "pour"}});
  EXPECT_EQ(scene.protocol.packing, scene::PackingMethod::pour);
  EXPECT_EQ(scene.protocol.pour.height_factor, 4.0);
  EXPECT_EQ(scene.protocol.pour.duration, 0.3);
  const std::string printed = scene::print_scene(scene);
  EXPECT_NE(printed.find("\"packing\": \"pour\""), std::string::npos);
  EXPECT_NE(printed.find("\"height_factor\": 4.0"), std::string::npos) << printed;
  const scene::SceneSpec again = scene::parse_scene(printed);
  EXPECT_EQ(again, scene);
  EXPECT_EQ(scene::print_scene(again), printed);

  const scene::SceneSpec given = tiny({{"/protocol/packing", "pour"}, {"/protocol/pour/height_factor", "2.5"},
                                       {"/protocol/pour/duration", "0.25"}});
  EXPECT_EQ(given.protocol.pour, (scene::PourStage{.height_factor = 2.5, .duration = 0.25}));
  EXPECT_EQ(scene::parse_scene(scene::print_scene(given)), given);
}

TEST(PourScene, DurationScalesAsATime) {
  const std::vector<scene::Override> pour{{"/protocol/packing", "pour"}, {"/protocol/pour/duration", "0.25"}};
  std::vector<scene::Override> scaled_overrides = pour;
  scaled_overrides.push_back({"/scale/alpha", "4"});
  const scene::SceneSpec base = tiny(pour);
  const scene::SceneSpec scaled = tiny(scaled_overrides);
  EXPECT_EQ(scaled.protocol.pour.duration, 2.0 * base.protocol.pour.duration);  // alpha^(1/2)
  EXPECT_EQ(scaled.protocol.pour.height_factor, base.protocol.pour.height_factor);  // dimensionless
  EXPECT_EQ(scene::parse_scene(scene::print_scene(scaled)), scaled);
}

TEST(PourScene, BadInputNamesPointerAndReason) {
  expect_issue({{"/protocol/packing", "poor"}}, "/protocol/packing",
               "must be one of \"growth\", \"pour\" (got \"poor\")");
  expect_issue({{"/protocol/packing", "pour"}, {"/protocol/pour/height_factor", "0.5"}},
               "/protocol/pour/height_factor", "must be in (1, 20] (got 0.5)");
  expect_issue({{"/protocol/packing", "pour"}, {"/protocol/pour/height_factor", "25"}},
               "/protocol/pour/height_factor", "must be in (1, 20] (got 25)");
  expect_issue({{"/protocol/packing", "pour"}, {"/protocol/pour/duration", "0"}}, "/protocol/pour/duration",
               "must be > 0 (got 0)");
  expect_issue({{"/protocol/pour/height_factor", "2"}}, "/protocol/pour", "only used by packing \"pour\"");
  expect_issue({{"/protocol/packing", "growth"}, {"/protocol/pour", "{}"}}, "/protocol/pour",
               "only used by packing \"pour\"");
  expect_issue({{"/protocol/packing", "pour"}, {"/protocol/pour/height", "2"}}, "/protocol/pour/height",
               "unknown key (accepted keys: height_factor, duration)");
  // The free protocol refuses both keys.
  expect_issue({{"/protocol", R"({"type": "free", "duration": 1, "packing": "pour"})"}}, "/protocol/packing",
               "only used by the direct_shear protocol");
}

// The column: the particles at full size between the box's bottom and the column's top, which
// the upper side walls and the plate reach.
TEST(PourSetup, ColumnWallsAndPlateReachItsTop) {
  const scene::SceneSpec scene = tiny({{"/protocol/packing", "pour"}});
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
  const scene::ShearBox& box = *scene.shear_box;
  const protocol::ShearBoxLevels levels = protocol::shear_box_levels(box);
  const double top = protocol::fill_top(box, scene.protocol);
  EXPECT_DOUBLE_EQ(top - levels.bottom, 4.0 * (levels.top - levels.bottom));
  const auto& walls = world.built.walls;
  EXPECT_EQ(walls[static_cast<std::size_t>(world.walls.plate)].point.z(), top);
  for (const int side : {world.walls.upper_x_minus, world.walls.upper_x_plus, world.walls.upper_y_minus,
                         world.walls.upper_y_plus}) {
    const auto& panel = walls[static_cast<std::size_t>(side)];
    EXPECT_NEAR(panel.point.z() + panel.half_length_v, top, 1e-15) << panel.name;
    EXPECT_NEAR(panel.point.z() - panel.half_length_v, 0.5 * box.gap, 1e-15) << panel.name;
  }
  ASSERT_EQ(world.built.bodies.size(), 38u);
  double highest = levels.bottom;
  for (const auto& body : world.built.bodies) {
    EXPECT_GT(body.position.z(), levels.bottom);
    EXPECT_LT(body.position.z(), top);
    highest = std::max(highest, body.position.z());
  }
  EXPECT_GT(highest, levels.top) << "the column above the box is used";

  // Growth keeps the box closed at its top, with the side walls half an upper height above it.
  const scene::SceneSpec growth = tiny();
  const protocol::DirectShearWorld grown = protocol::build_direct_shear_world(growth, nullptr);
  const auto& grown_walls = grown.built.walls;
  EXPECT_EQ(grown_walls[static_cast<std::size_t>(grown.walls.plate)].point.z(), levels.top);
  EXPECT_EQ(grown_walls[static_cast<std::size_t>(grown.walls.upper_x_minus)].half_length_v, 0.75 * box.upper_height);
}

TEST(PourRun, TinyScenePoursLoadsAndShears) {
  // The default column of 4 box heights (at 3, random insertion of tiny's 38 clumps, up to
  // 11.5 mm long, in a 2.5 cm wide column, fails for 3 of the seeds 0-9; at 4 for none).
  const scene::SceneSpec scene = tiny({{"/protocol/packing", "pour"}});
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
  scene::DemNumerics numerics = scene.numerics.dem;
  numerics.threads = 1;
  dem::DemEngine engine(world.built, numerics);
  const protocol::DirectShearOptions options = protocol::prepare_engine(engine, world, scene);
  struct : protocol::RunObserver {
    void record(const protocol::Engine&) override {}
    void progress(const std::string&, double, const protocol::Engine&) override {}
    void series(const protocol::ShearSeriesRecord&) override {}
  } observer;
  const protocol::DirectShearResult r =
      protocol::run_direct_shear(engine, world.built, world.walls, scene, options, observer);

  for (const auto& stage : r.stages) EXPECT_GT(stage.steps, 0);
  // The pour stage: pour.duration (0.3 s) of fall and growth.settle_time (0.02 s) of settling.
  EXPECT_EQ(r.stages[0].steps, std::llround(0.3 / engine.time_step()) + std::llround(0.02 / engine.time_step()));
  EXPECT_TRUE(r.loading_converged);
  EXPECT_EQ(r.escaped_particles, 0);
  // Every centre of mass inside the box at the end, below the plate, no tolerance: the upper
  // box spans x in [-L/2, L/2], the lower one [-L/2 + S, L/2 + S].
  const scene::ShearBox& box = *scene.shear_box;
  const double bottom = protocol::shear_box_levels(box).bottom;
  const double plate_z = engine.wall_point(world.walls.plate).z();
  // The plate came down from the column's top (7.4 cm higher) onto the packing, which fills the
  // box to its top within a particle (measured: 0.72 mm above it at the end; the side walls hold it).
  EXPECT_NEAR(plate_z, protocol::shear_box_levels(box).top, r.mean_diameter);
  for (const auto& x : engine.bodies().position) {
    EXPECT_GT(x.z(), bottom);
    EXPECT_LT(x.z(), plate_z);
    EXPECT_LT(std::abs(x.y()), 0.5 * box.width);
    EXPECT_GT(x.x(), -0.5 * box.length);
    EXPECT_LT(x.x(), 0.5 * box.length + scene.protocol.shear_displacement);
  }
  // Measured on seeds 0-4: pour 0.438-0.469 (0.438 here), growth of the same scene 0.453-0.486;
  // the bounds admit a somewhat looser or denser packing than either, nothing else.
  EXPECT_GT(r.packing_fraction, 0.40);
  EXPECT_LT(r.packing_fraction, 0.50);
  // The sample resists the shear, and a looser packing than the grown ones shears with less
  // resistance than they do: below three packing spreads above their mean (tiny_scene_figures.h).
  EXPECT_GT(r.mu_b_mean, 0.0);
  EXPECT_LT(r.mu_b_mean, testing::kTinyMuBMean + 3.0 * testing::kTinyMuBSpread);
  std::printf("tiny pour: packing %.4f, coordination %.2f, mu_b_mean %.4f, steps %lld %lld %lld\n",
              r.packing_fraction, r.coordination_number, r.mu_b_mean, static_cast<long long>(r.stages[0].steps),
              static_cast<long long>(r.stages[1].steps), static_cast<long long>(r.stages[2].steps));
}

// A column too short for the particles says which key to raise.
TEST(PourSetup, FailedInsertionNamesTheHeightFactor) {
  const scene::SceneSpec scene = tiny({{"/protocol/packing", "pour"}, {"/protocol/pour/height_factor", "1.2"}});
  try {
    protocol::build_direct_shear_world(scene, nullptr);
    FAIL() << "the particles were inserted";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_TRUE(message.starts_with("/particles/0: random insertion placed only ")) << message;
    EXPECT_NE(message.find("raise /protocol/pour/height_factor, now 1.2"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace shearbox
