// The LIGGGHTS deck's time step comes from the core's critical step (core::chosen_time_step), not
// from a DEM engine built for it: it must be the DEM engine's step bit for bit, so the deck is the
// same one, and a step above the limit is refused before anything is written.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "dem/dem_engine.h"
#include "liggghts/liggghts_backend.h"
#include "liggghts/liggghts_deck.h"
#include "scene/scene_parser.h"

namespace shearbox {
namespace {

using testing_support::read_text;
using testing_support::TempDirectory;

scene::SceneSpec pour_scene(const std::string& name, const std::vector<std::string>& settings) {
  std::vector<scene::Override> overrides{scene::parse_override("/protocol/packing=pour")};
  for (const std::string& setting : settings) overrides.push_back(scene::parse_override(setting));
  return scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/" + name, overrides);
}

// The three shipped direct-shear scenes, at the default fraction, another fraction, a given step
// below the limit and a forced one above it: the same double as the DEM engine's, and the same deck.
TEST(LiggghtsTimeStep, IsTheDemEnginesStepBitForBitAndWritesTheSameDeck) {
  TempDirectory scratch("liggghts_time_step");
  for (const std::string name : {"tiny.json", "quick.json", "table1.json"}) {
    const double limit = [&] {
      const scene::SceneSpec scene = pour_scene(name, {});
      const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
      return dem::DemEngine(world.built, scene.numerics.dem).info().time_step_limit;
    }();
    ASSERT_GT(limit, 0.0) << name;
    const std::vector<std::vector<std::string>> numerics{
        {},
        {"/numerics/dem/time_step_fraction=0.1"},
        {fmt::format("/numerics/dem={{\"time_step\": {:.17g}}}", 0.5 * limit)},
        {fmt::format("/numerics/dem={{\"time_step\": {:.17g}, \"force_time_step\": true}}", 1.1 * limit)}};
    for (const auto& settings : numerics) {
      const scene::SceneSpec scene = pour_scene(name, settings);
      const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
      const double dem_step = dem::DemEngine(world.built, scene.numerics.dem).time_step();
      const double liggghts_step = liggghts::liggghts_time_step(scene, world.built);
      const std::string label = name + (settings.empty() ? std::string(" default") : " " + settings.front());
      EXPECT_EQ(liggghts_step, dem_step) << label;
      const auto deck_with = [&](double step, const std::string& folder) {
        return read_text(liggghts::write_liggghts_deck(scene, world, step, scratch.path() / folder).path);
      };
      EXPECT_EQ(deck_with(liggghts_step, "core"), deck_with(dem_step, "dem")) << label;
    }
  }
}

TEST(LiggghtsTimeStep, AStepAboveTheLimitIsRefusedBeforeTheFolderIsMade) {
  TempDirectory scratch("liggghts_step_refused");
  const testing_support::CommandResult result = testing_support::run_shearbox(
      "run " + testing_support::kTiny + " --backend liggghts --set /protocol/packing=pour --set '/numerics/dem={\"time_step\": 0.001}' --out '" +
          (scratch.path() / "run").string() + "'",
      scratch.path());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("/numerics/dem/time_step"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("above the stability limit"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "run"));
}

}  // namespace
}  // namespace shearbox
