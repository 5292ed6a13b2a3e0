// `shearbox compare` and `shearbox tradeoff` as processes on a shortened tiny scene, and their
// report arithmetic (curve differences, noise floor, tolerance) on data made here.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "report/compare_report.h"
#include "report/tradeoff_report.h"
#include "study/tradeoff_assessment.h"

namespace shearbox {
namespace {

using testing_support::quoted;
using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

using testing_support::kTiny;
using testing_support::kShort;

TEST(CompareCommand, SharedPackingReportWithChartsSnapshotAndBothEngines) {
  const TempDirectory directory("compare_shared");
  const auto out = directory.path() / "out";
  const auto result = run_shearbox("compare " + kTiny + " --backends dem,bullet --skip-elementary --out " +
                                       quoted(out.string()) + kShort,
                                   directory.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"report.md", "compare.json", "mu_b.png", "z_star.png", "packing.png", "packing.json",
                           "runs/dem/summary.json", "runs/bullet/summary.json", "runs/packing/summary.json"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  const auto json = nlohmann::json::parse(read_text(out / "compare.json"));
  EXPECT_EQ(json["packing"], "shared");
  // The DEM continues its own packing bit for bit: its plate does not move in re-equilibration.
  EXPECT_EQ(json["figures"]["reequilibration_plate_change"]["dem"].get<double>(), 0.0);
  // The table's difference is the difference of the two summaries.
  const auto dem = nlohmann::json::parse(read_text(out / "runs/dem/summary.json"));
  const auto bullet = nlohmann::json::parse(read_text(out / "runs/bullet/summary.json"));
  EXPECT_NEAR(json["figures"]["mu_b_mean"]["difference_bullet"].get<double>(),
              bullet["mu_b_mean"].get<double>() - dem["mu_b_mean"].get<double>(), 1e-12);
  EXPECT_GT(json["curves"]["bullet"]["points"].get<int>(), 10);
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("**Packing: shared.**"), std::string::npos);
  EXPECT_NE(report.find("speed ratio"), std::string::npos);
}

TEST(CompareCommand, BadBackendIsBadInputNamingTheOption) {
  const TempDirectory directory("compare_bad");
  const auto result = run_shearbox("compare " + kTiny + " --backends dem,nope --out " +
                                       quoted((directory.path() / "out").string()),
                                   directory.path());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--backends: unknown backend 'nope'"), std::string::npos) << result.err;
}

// compare, tradeoff and stress take the engine list the same way: one option, --backends, split
// and checked by CLI11 before any work (run keeps --backend, one engine).
TEST(BackendsOption, IsOneOptionCheckedTheSameWayByEveryCommand) {
  const TempDirectory directory("backends_option");
  const std::string out = " --out " + quoted((directory.path() / "out").string());
  for (const std::string& command : {"compare " + kTiny, "tradeoff " + kTiny, "stress --scene " + kTiny}) {
    const auto unknown = run_shearbox(command + " --backends dem,nope" + out, directory.path());
    EXPECT_EQ(unknown.exit_code, 2) << command;
    EXPECT_NE(unknown.err.find("--backends: unknown backend 'nope' (known: dem, bullet, liggghts)"), std::string::npos)
        << command << ": " << unknown.err;
    const auto twice = run_shearbox(command + " --backends dem,dem" + out, directory.path());
    EXPECT_EQ(twice.exit_code, 2) << command;
    EXPECT_NE(twice.err.find("--backends: 'dem' is given twice"), std::string::npos) << command << ": " << twice.err;
  }
  EXPECT_FALSE(std::filesystem::exists(directory.path() / "out"));  // refused before any work
  const auto old_name = run_shearbox("tradeoff " + kTiny + " --backend dem" + out, directory.path());
  EXPECT_EQ(old_name.exit_code, 2);
}

TEST(CompareReport, CurveDifferenceInterpolatesOverTheCommonRange) {
  // other = reference + 0.1 on mu_b, z* identical; the other curve covers only x* in [0.5, 2].
  report::ShearCurve reference{
      .x_star = {0.0, 1.0, 2.0, 3.0}, .z_star = {0.0, 0.1, 0.2, 0.3}, .mu_b = {0.5, 0.6, 0.7, 0.8}};
  report::ShearCurve other{.x_star = {0.5, 2.0}, .z_star = {0.05, 0.2}, .mu_b = {0.65, 0.8}};
  const report::CurveDifference d = report::curve_difference(reference, other);
  EXPECT_EQ(d.points, 2);  // x* = 1 and 2
  EXPECT_NEAR(d.mu_b_rms, 0.1, 1e-12);
  EXPECT_NEAR(d.z_star_rms, 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(report::curve_difference(reference, {}).mu_b_rms));
}

// A finished run whose summary holds the three figures and a wall time.
report::RunOutcome fake_run(double mu_mean, double mu_peak, double dilation, double wall, int exit_code = 0) {
  report::RunOutcome run;
  run.exit_code = exit_code;
  run.folder.summary = report::parse_run_summary({{"mu_b_mean", mu_mean}, {"mu_b_peak", mu_peak},
                                                  {"dilation_final", dilation}, {"wall_time_s", wall},
                                                  {"protocol", "direct_shear"}, {"interrupted", false}});
  return run;
}

TEST(TradeoffReport, NoiseFloorToleranceAndCheapestSetting) {
  report::TradeoffSettingRuns reference{{"ref", "dem", "", {}, false},
                                        {fake_run(0.50, 1.0, 0.10, 10), fake_run(0.60, 1.0, 0.10, 10),
                                         fake_run(0.70, 1.0, 0.10, 10)}};
  // Within: mu_b_mean off by 0.09 < noise floor 0.1; peak off by 4 % < 5 %; dilation equal.
  report::TradeoffSettingRuns close{{"close", "dem", "", {}, false},
                                    {fake_run(0.69, 1.04, 0.10, 2), fake_run(0.69, 1.04, 0.10, 2),
                                     fake_run(0.69, 1.04, 0.10, 2)}};
  // Cheaper but the peak is off by 6 %.
  report::TradeoffSettingRuns cheap{{"cheap", "dem", "", {}, false},
                                    {fake_run(0.6, 1.06, 0.10, 1), fake_run(0.6, 1.06, 0.10, 1),
                                     fake_run(0.6, 1.06, 0.10, 1)}};
  // Accurate but one run failed.
  report::TradeoffSettingRuns failed{{"failed", "dem", "", {}, false},
                                     {fake_run(0.6, 1.0, 0.10, 0.5), fake_run(0.6, 1.0, 0.10, 0.5),
                                      fake_run(0.6, 1.0, 0.10, 0.5, 3)}};
  const auto a = study::assess_tradeoff({reference, close, cheap, failed}, 0);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_NEAR(a[0].metrics[0].spread, 0.1, 1e-12);      // sample standard deviation of 0.5, 0.6, 0.7
  EXPECT_NEAR(a[0].metrics[0].tolerance, 0.1, 1e-12);   // the noise floor beats 5 % of 0.6
  EXPECT_NEAR(a[0].metrics[1].tolerance, 0.05, 1e-12);  // no spread: 5 % of 1.0
  EXPECT_TRUE(a[1].within_tolerance);
  EXPECT_NEAR(a[1].metrics[0].error, 0.09, 1e-12);
  EXPECT_FALSE(a[2].within_tolerance);
  EXPECT_NEAR(a[2].worst_normalised_error, 0.06 / 0.05, 1e-9);
  EXPECT_FALSE(a[3].within_tolerance);
  EXPECT_EQ(a[3].finished, 2);
  EXPECT_NEAR(a[1].wall_time_s, 2.0, 1e-12);
}

TEST(TradeoffCommand, RunsEachSettingOnEverySeedAndNamesTheReference) {
  const TempDirectory directory("tradeoff");
  const auto out = directory.path() / "out";
  const auto result = run_shearbox("tradeoff " + kTiny + " --backends dem --seeds 2 --reference-fraction 0.1 "
                                   "--settings dem-f0.2 --out " + quoted(out.string()) + kShort,
                                   directory.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(read_text(out / "tradeoff.json"));
  EXPECT_EQ(json["reference"], "dem-f0.1");
  ASSERT_TRUE(json["settings"].contains("dem-f0.2"));
  EXPECT_EQ(json["settings"]["dem-f0.2"]["runs"], 2);
  EXPECT_FALSE(json["settings"].contains("dem-linear"));
  // Different seeds make different packings: the noise floor is not zero.
  EXPECT_GT(json["noise_floor"]["mu_b_mean"]["spread"].get<double>(), 0.0);
  // Twice the step: fewer steps for the same simulated time.
  const auto fine = nlohmann::json::parse(read_text(out / "runs/dem-f0.1/seed-1/summary.json"));
  const auto coarse = nlohmann::json::parse(read_text(out / "runs/dem-f0.2/seed-1/summary.json"));
  EXPECT_NEAR(coarse["time_step"].get<double>() / fine["time_step"].get<double>(), 2.0, 1e-9);
  EXPECT_TRUE(std::filesystem::exists(out / "pareto_mu_b_mean.png"));
  EXPECT_NE(read_text(out / "report.md").find("## Recommendation"), std::string::npos);
}

}  // namespace
}  // namespace shearbox
