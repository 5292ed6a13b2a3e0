// Light loads (README "Light loads"): a packing grown in the paper's closed box is pressed against
// the held plate and throws it when loading frees it under a light load; growth.headroom 0.5
// grows it with room above, so nothing is stored and the plate stays put, on both engines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.h"

namespace shearbox {
namespace {

using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

struct LightLoadRun {
  int exit_code = -1;
  std::string err;
  nlohmann::json summary;
};

// The tiny scene at 5 kPa (P = 3.125 N, a tenth of its 50 kPa), each engine at its default step,
// with a short shear: loading is what is measured.
LightLoadRun run_light_load(const TempDirectory& directory, const std::string& backend, int seed, double headroom) {
  const std::string name = backend + "-seed" + std::to_string(seed) + (headroom > 0.0 ? "-headroom" : "-closed");
  const auto out = directory.path() / name;
  const auto result = run_shearbox(
      "run " + testing_support::quoted(SHEARBOX_SOURCE_DIR "/scenes/tiny.json") + " --backend " + backend +
          " --set /protocol/normal_load=3.125 --set /protocol/growth/headroom=" + std::to_string(headroom) +
          " --set /seed=" + std::to_string(seed) +
          " --set /protocol/shear_displacement=0.0006 --set /protocol/average_window=[0.0002,0.0006] --out " +
          testing_support::quoted(out.string()),
      directory.path());
  LightLoadRun run{result.exit_code, result.err, {}};
  if (result.exit_code == 0) run.summary = nlohmann::json::parse(read_text(out / "summary.json"));
  return run;
}

double rise_in_diameters(const nlohmann::json& summary) {
  return summary.at("plate_rise_in_loading").get<double>() / summary.at("mean_diameter").get<double>();
}

// Measured (this test's runs): with headroom 0.5 the plate rises at most 0.037 D in loading
// (DEM 0.013 / 0.025 / 0.037, Bullet 0.005 / 0.013 / 0.009 D on seeds 1-3) and nothing presses it
// at the end of growth but a grain or two (DEM seed 1: 0.89 N, the rest 0). Bound 0.15 D.
TEST(LightLoad, HeadroomKeepsTheGrownPackingFromThrowingThePlate) {
  TempDirectory directory("light_load_headroom");
  for (const std::string backend : {"dem", "bullet"}) {
    for (int seed = 1; seed <= 3; ++seed) {
      const LightLoadRun run = run_light_load(directory, backend, seed, 0.5);
      ASSERT_EQ(run.exit_code, 0) << backend << " seed " << seed << ": " << run.err;
      const double rise = rise_in_diameters(run.summary);
      std::printf("[ measured ] %s seed %d, headroom 0.5: pushed %.3g N after growth, plate rose %.3f D in loading\n",
                  backend.c_str(), seed, run.summary.at("plate_force_after_growth").get<double>(), rise);
      EXPECT_LT(rise, 0.15) << backend << " seed " << seed;
      EXPECT_EQ(run.summary.at("escaped_particles").get<std::int64_t>(), 0);
      EXPECT_LT(run.summary.at("checks").at("plate_force_error").get<double>(), 0.05);
      EXPECT_EQ(run.err.find("threw the plate"), std::string::npos) << run.err;
    }
  }
}

// The same scene in the closed box (headroom 0, the default): Bullet's grown packings press the
// held plate with 10.2 / 1.7 / 25.9 N against the 3.1 N load and throw it 0.73 / 0.09 / 1.51 D
// (on quick at 5 kPa 229 and 257 N against 12.5 N: 2.6 and 3.0 D, and seed 2 out of the box).
// The run that throws it more than a grain says so.
TEST(LightLoad, TheClosedBoxThrowsThePlateAndTheRunWarns) {
  TempDirectory directory("light_load_closed");
  const double load = 3.125;  // N
  double largest_rise = 0.0, largest_push = 0.0;
  bool warned = false;
  for (int seed = 1; seed <= 3; ++seed) {
    const LightLoadRun run = run_light_load(directory, "bullet", seed, 0.0);
    ASSERT_EQ(run.exit_code, 0) << "seed " << seed << ": " << run.err;
    const double rise = rise_in_diameters(run.summary);
    std::printf("[ measured ] bullet seed %d, headroom 0: pushed %.3g N after growth, plate rose %.3f D in loading\n",
                seed, run.summary.at("plate_force_after_growth").get<double>(), rise);
    largest_push = std::max(largest_push, run.summary.at("plate_force_after_growth").get<double>());
    largest_rise = std::max(largest_rise, rise);
    if (rise > 1.0) warned = warned || run.err.find("threw the plate") != std::string::npos;
    else EXPECT_EQ(run.err.find("threw the plate"), std::string::npos) << run.err;
  }
  EXPECT_GT(largest_push, 2.0 * load);
  EXPECT_GT(largest_rise, 1.0);
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace shearbox
