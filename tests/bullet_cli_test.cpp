// The Bullet backend end to end: `shearbox run scenes/tiny.json --backend bullet` runs the shared
// direct-shear protocol and writes a summary whose figures are finite and whose checks hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace shearbox {
namespace {

using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

TEST(BulletCli, TinySceneEndToEnd) {
  TempDirectory directory("bullet_tiny");
  const auto out = directory.path() / "run";
  const auto result = run_shearbox(std::string("run '") + SHEARBOX_SOURCE_DIR + "/scenes/tiny.json' --backend bullet --out '" +
                                       out.string() + "'",
                                   directory.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary.at("backend"), "bullet");
  EXPECT_EQ(summary.at("scalar_bytes").get<int>(), 8);
  const double mu = summary.at("mu_b_mean").get<double>();
  EXPECT_TRUE(std::isfinite(mu));
  EXPECT_GT(mu, 0.0);
  EXPECT_EQ(summary.at("escaped_particles").get<std::int64_t>(), 0);
  const auto& checks = summary.at("checks");
  const double plate_error = checks.at("plate_force_error").get<double>();
  std::printf("[ measured ] tiny/bullet: mu_b_mean %.4f, plate_force_error %.3g, shear_balance_error %.3g, "
              "max overlap %.3g, %lld steps in %.2f s\n",
              mu, plate_error, checks.value("shear_balance_error", -1.0), summary.value("max_overlap_ratio", -1.0),
              static_cast<long long>(summary.at("steps").get<std::int64_t>()), summary.value("wall_time_s", -1.0));
  // The plate's particle force averages to the load (the plate's own law makes it so on average).
  EXPECT_LT(plate_error, 0.05);
}

// A packing grown and loaded by the DEM backend, sheared by Bullet: Bullet first settles the
// DEM's Hertz overlaps under the load and reports how far the plate moved.
TEST(BulletCli, ShearsAPackingMadeByTheDemBackend) {
  TempDirectory directory("bullet_from_dem");
  const std::string scene = testing_support::quoted(SHEARBOX_SOURCE_DIR "/scenes/tiny.json");
  const std::string state = testing_support::quoted((directory.path() / "state.json").string());
  auto dem = run_shearbox("run " + scene + " --out " + testing_support::quoted((directory.path() / "dem").string()) +
                              " --save-state " + state,
                          directory.path());
  ASSERT_EQ(dem.exit_code, 0) << dem.err;
  const auto out = directory.path() / "bullet";
  auto bullet = run_shearbox("run " + scene + " --backend bullet --from-state " + state + " --out " +
                                 testing_support::quoted(out.string()),
                             directory.path());
  ASSERT_EQ(bullet.exit_code, 0) << bullet.err;
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary.at("escaped_particles").get<std::int64_t>(), 0);
  EXPECT_TRUE(std::isfinite(summary.at("mu_b_mean").get<double>()));
  const double change = summary.at("reequilibration_plate_change").get<double>();
  const double diameter = summary.at("mean_diameter").get<double>();
  std::printf("[ measured ] DEM packing on Bullet: plate moved %.3g m (%.3g D) while re-equilibrating\n", change,
              change / diameter);
  EXPECT_NE(change, 0.0);  // the stage ran
  // Measured with soft contacts (the default): the plate moves 0.06 D (0.3 mm) while Bullet's
  // linear springs take over the DEM's Hertz overlaps (a few % of the radius). Rigid contacts
  // sank it 0.65 D (docs/bullet.md, "Rigid contacts under load"): the bound tells them apart.
  EXPECT_LT(std::abs(change), 0.3 * diameter);
}

// Rigid contacts hold a loaded packing (docs/bullet.md, "The rigid mode"): split impulse off,
// restitution and no positional correction for impacts only (approach speed >= sqrt(g D)), the
// plate a dynamic Bullet body. Two measures:
// - each engine grows its own packing of the tiny scene on seeds 1-3 (tiny packings scatter by
//   +-10 %, so one seed says little): the mean plate height after loading within 15 % of the
//   DEM's. Measured (this test's short shear): DEM 10.86 / 9.41 / 10.52 mm, rigid 10.22 / 11.24 /
//   10.65 mm, means +4.3 %; before the rigid mode, 8.0 / 7.0 / 8.2 mm (-25 %, docs/bullet.md);
// - Bullet rigid shears the DEM's own packing of seed 0 under the same load: the plate settles by
//   -0.167 D while Bullet takes the packing over (full shear, split impulse on: -0.43 D; before the rigid
//   mode, -0.65 D). Bound 0.25 D.
TEST(BulletRigid, HoldsTheLoadedTinyPackingAsTheDemDoes) {
  TempDirectory directory("bullet_rigid_tiny");
  const std::string scene = testing_support::quoted(SHEARBOX_SOURCE_DIR "/scenes/tiny.json");
  const std::string rigid = " --backend bullet --set /numerics/bullet/contact=rigid";
  // Loading is what this measures: a short shear.
  const std::string short_shear = " --set /protocol/shear_displacement=0.0006 --set /protocol/average_window=[0.0002,0.0006]";
  auto run = [&](const std::string& name, const std::string& options) {
    const auto out = directory.path() / name;
    const auto result = run_shearbox("run " + scene + options + short_shear + " --out " + testing_support::quoted(out.string()),
                                     directory.path());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
    EXPECT_LT(summary.at("checks").at("plate_force_error").get<double>(), 1e-3) << name;
    return summary;
  };
  double dem_sum = 0.0, rigid_sum = 0.0;
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string seed_option = " --set /seed=" + std::to_string(seed);
    const double dem = run("dem" + std::to_string(seed), seed_option).at("plate_z_after_loading").get<double>();
    const double bullet = run("rigid" + std::to_string(seed), rigid + seed_option).at("plate_z_after_loading").get<double>();
    std::printf("[ measured ] seed %d: plate after loading DEM %.3f mm, Bullet rigid %.3f mm (%+.1f %%)\n", seed,
                1e3 * dem, 1e3 * bullet, 100.0 * (bullet / dem - 1.0));
    dem_sum += dem;
    rigid_sum += bullet;
  }
  std::printf("[ measured ] mean over the seeds: rigid / DEM = %.4f\n", rigid_sum / dem_sum);
  EXPECT_NEAR(rigid_sum / dem_sum, 1.0, 0.15);

  const std::string state = testing_support::quoted((directory.path() / "state.json").string());
  run("dem-state", " --save-state " + state);
  const auto summary = run("rigid-from-dem", rigid + " --from-state " + state);
  const double change = summary.at("reequilibration_plate_change").get<double>() / summary.at("mean_diameter").get<double>();
  std::printf("[ measured ] the DEM's packing under Bullet rigid: the plate moves %.3f D\n", change);
  EXPECT_LT(std::abs(change), 0.25);
}

#ifdef SHEARBOX_FLOAT32_EXECUTABLE
// `shearbox-float32` links Debian's single-precision Bullet: its engine passes the ABI check it
// makes at construction (a mismatch exits with an error) and runs the protocol to the end.
TEST(BulletCli, Float32ExecutableRunsTheTinyScene) {
  TempDirectory directory("bullet_float32");
  const auto out = directory.path() / "run";
  const auto result = testing_support::run_executable(
      SHEARBOX_FLOAT32_EXECUTABLE,
      "run " + testing_support::quoted(SHEARBOX_SOURCE_DIR "/scenes/tiny.json") +
          " --backend bullet --set /protocol/shear_displacement=0.0006 --set /protocol/average_window=[0.0002,0.0006]"
          " --out " + testing_support::quoted(out.string()),
      directory.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary.at("scalar_bytes").get<int>(), 4);
  EXPECT_TRUE(std::isfinite(summary.at("mu_b_mean").get<double>()));
  EXPECT_EQ(summary.at("escaped_particles").get<std::int64_t>(), 0);
  EXPECT_LT(summary.at("checks").at("plate_force_error").get<double>(), 0.05);
}
#endif

}  // namespace
}  // namespace shearbox
