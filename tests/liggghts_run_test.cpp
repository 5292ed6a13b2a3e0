// `shearbox run scenes/tiny.json --backend liggghts --set /protocol/packing=pour` on 1 and 2
// ranks: LIGGGHTS pours, loads and shears the tiny scene, and shearbox's outputs come back with
// the plate carrying P + W_P and every particle in the box. Labelled `slow` (about 30 s a run).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "report/output_writer.h"

namespace shearbox {
namespace {

using testing_support::CommandResult;
using testing_support::kShort;
using testing_support::kTiny;
using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

void expect_a_loaded_shear(const std::string& ranks, const std::string& name) {
  TempDirectory scratch(name);
  const std::filesystem::path out = scratch.path() / "run";
  const CommandResult result = run_shearbox("run " + kTiny + " --backend liggghts --set /protocol/packing=pour" +
                                                kShort + ranks + " --out '" + out.string() + "'",
                                            scratch.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(summary["backend"], "liggghts");
  EXPECT_EQ(summary["bodies"], 38);
  EXPECT_EQ(summary["escaped_particles"], 0);
  for (const char* key : {"mu_b_mean", "mu_b_peak", "x_star_at_peak", "dilation_final", "packing_fraction",
                          "coordination_number", "loading_converged", "plate_z_after_loading", "stages", "checks"})
    EXPECT_TRUE(summary.contains(key)) << key;
  // What LIGGGHTS does not report is absent, not zero.
  for (const char* key : {"max_overlap_ratio", "force_chains", "model_range"})
    EXPECT_FALSE(summary.contains(key)) << key;
  // At rest the particles carry P + W_P: the servo holds it over the window within 5 %.
  EXPECT_LT(summary["checks"]["plate_force_error"].get<double>(), 0.05);
  // Newton's third law through the sample: F_S against the lower box's x-force.
  EXPECT_LT(summary["checks"]["shear_balance_error"].get<double>(), 0.05);
  // A poured pair packing is loose: between random loose and densest packings of such clumps.
  const double packing = summary["packing_fraction"].get<double>();
  EXPECT_GT(packing, 0.3);
  EXPECT_LT(packing, 0.74);
  const double mu = summary["mu_b_mean"].get<double>();
  EXPECT_GT(mu, 0.05);  // a frictional packing (particle friction 0.8) resists shear
  EXPECT_LT(mu, 2.0);
  // series.csv has the columns of every backend.
  const std::string series = read_text(out / "series.csv");
  std::string header;
  for (const std::string& column : report::series_columns()) header += (header.empty() ? "" : ",") + column;
  EXPECT_EQ(series.substr(0, series.find('\n')), header);
  EXPECT_NE(series.find(",shear,"), std::string::npos);
  EXPECT_NE(read_text(out / "walls.csv").find("plate"), std::string::npos);
}

TEST(LiggghtsRun, TinyPourOnOneRankCarriesTheLoadAndKeepsEveryParticle) { expect_a_loaded_shear("", "liggghts_run1"); }

TEST(LiggghtsRun, TinyPourOnTwoRanksCarriesTheLoadAndKeepsEveryParticle) {
  expect_a_loaded_shear(" --ranks 2", "liggghts_run2");
}

}  // namespace
}  // namespace shearbox
