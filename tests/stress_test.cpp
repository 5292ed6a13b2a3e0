// The model-range warning of summary.json and stderr, a blow-up's exit code and kept files, and
// `shearbox stress` on a shortened tiny scene.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "report/run_summary.h"

namespace shearbox {
namespace {

using testing_support::quoted;
using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

using testing_support::kTiny;
using testing_support::kShort;

TEST(ModelRange, HighLoadIsFlaggedInTheSummaryAndOnStderr) {
  const TempDirectory directory("model_range");
  // 500 kPa on E = 58 MPa grains: measured p99 of the overlap ratio 0.42 and largest 0.52.
  const auto result = run_shearbox("run " + kTiny + " --out " + quoted((directory.path() / "out").string()) +
                                       kShort + " --set /protocol/normal_load=312.5",
                                   directory.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(read_text(directory.path() / "out" / "summary.json"));
  const auto& range = summary["model_range"];
  EXPECT_TRUE(range["overlap_above_10_percent"].get<bool>());
  EXPECT_TRUE(range["max_overlap_above_10_percent"].get<bool>());
  EXPECT_GT(range["worst_stage_overlap_ratio_p99"].get<double>(), 0.1);
  EXPECT_NE(range["worst_stage"], "growth");
  EXPECT_NE(result.err.find("warning: the contact model left its valid range"), std::string::npos) << result.err;
}

TEST(ModelRange, FlagsFollowTheThresholdAndTheWarningOnlyWhenSet) {
  nlohmann::json summary{{"model_range",
                          {{"overlap_above_10_percent", false}, {"max_overlap_above_10_percent", false},
                           {"max_overlap_ratio", 0.05}, {"worst_stage_overlap_ratio_p99", 0.03}, {"worst_stage", "shear"}}}};
  EXPECT_EQ(report::model_range_warning(report::parse_run_summary(summary)), "");
  summary["model_range"]["max_overlap_above_10_percent"] = true;
  summary["model_range"]["max_overlap_ratio"] = 0.12;
  const std::string warning = report::model_range_warning(report::parse_run_summary(summary));
  EXPECT_NE(warning.find("largest only"), std::string::npos) << warning;
  EXPECT_NE(warning.find("0.12"), std::string::npos) << warning;
  EXPECT_EQ(report::model_range_warning(report::RunSummary{}), "");
}

TEST(Stress, BlowUpExitsThreeKeepingTheSeriesAndAnUnforcedStepIsRefused) {
  const TempDirectory directory("stress");
  const auto out = directory.path() / "out";
  const auto result = run_shearbox("stress --scene " + kTiny + " --backends dem --skip-elementary "
                                   "--cases dt-0.5,dt-1.1,dt-1.1-unforced --out " + quoted(out.string()) + kShort,
                                   directory.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(read_text(out / "stress.json"));
  ASSERT_EQ(json["cases"].size(), 3u);
  std::map<std::string, nlohmann::json> cases;
  for (const auto& c : json["cases"]) cases[c["name"].get<std::string>()] = c;
  EXPECT_EQ(cases["dt-0.5"]["exit_code"], 0);
  EXPECT_TRUE(cases["dt-0.5"]["finished"].get<bool>());
  // Above the limit, forced: the run stops with exit 3 and a message naming the step...
  EXPECT_EQ(cases["dt-1.1"]["exit_code"], 3);
  EXPECT_FALSE(cases["dt-1.1"]["finished"].get<bool>());
  EXPECT_NE(cases["dt-1.1"]["message"].get<std::string>().find("numerical failure at step"), std::string::npos);
  // ...keeping the series it wrote, without a summary.
  const auto blown = out / "runs" / "dt-1.1-dem";
  EXPECT_FALSE(std::filesystem::exists(blown / "summary.json"));
  const std::string series = read_text(blown / "series.csv");
  EXPECT_GT(std::count(series.begin(), series.end(), '\n'), 1);
  // Not forced: refused before it runs, naming the setting.
  EXPECT_EQ(cases["dt-1.1-unforced"]["exit_code"], 2);
  EXPECT_NE(cases["dt-1.1-unforced"]["message"].get<std::string>().find("/numerics/dem/time_step"),
            std::string::npos);
  EXPECT_NE(read_text(out / "report.md").find("dt_crit"), std::string::npos);
}

}  // namespace
}  // namespace shearbox
