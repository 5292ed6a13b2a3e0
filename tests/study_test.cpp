// The study layer's readers: the typed RunSummary through its one schema, the one CSV reader, the
// one interpolation and the one "is this run finished" check.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "report/run_summary.h"
#include "report/shear_curve.h"
#include "study/csv_table.h"
#include "study/run_folder.h"

namespace {

using namespace shearbox;
using namespace shearbox::testing_support;

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
}

// A direct-shear summary with every block set, each figure a distinct value.
report::RunSummary full_summary() {
  report::RunSummary s;
  s.backend = "dem";
  s.protocol = "direct_shear";
  s.steps = 123456789012;
  s.threads = 3;
  s.time_step = 1.25e-7;
  s.wall_time_s = 2.5;
  s.provenance = {"0.1.0", "abc", "0123456789abcdef"};
  s.interrupted = false;
  s.max_overlap_ratio = 0.28;
  s.model_range = {0.1, true, false, "shear", 0.168, 0.283};
  s.mu_b_mean = 0.59;
  s.mu_b_peak = 1.83;
  s.force_chains = report::ForceChainsSummary{};
  s.force_chains->chains = 7;
  s.force_chains->longest_chain_span = 4.5;
  s.lab = report::LabSummary{};
  s.lab->normal_control = "constant_stiffness";
  s.lab->normal_stiffness = 1e6;
  s.lab->stress_path = report::StressPathSummary{{1.0, 2.0}, {0.5, NAN}};
  s.fabric = report::FabricBlock{};
  s.fabric->final = report::FabricSummary{};
  s.fabric->final->tensor = {1, 2, 3, 4, 5, 6};
  s.stages["shear"] = {42, 1.5, 0.01, 0.28, 0.17};
  s.max_overlap_ratio_per_stage["shear"] = 0.28;
  s.checks = report::ChecksSummary{10.0, 1e-3, -9.9, 2e-3};
  return s;
}

TEST(RunSummarySchema, WritesAndReadsBackEveryFieldThroughOneFieldList) {
  const report::RunSummary written = full_summary();
  const nlohmann::json json = nlohmann::json::parse(report::summary_json(written).dump(2));
  const report::RunSummary read = report::parse_run_summary(json);
  EXPECT_EQ(report::summary_json(read).dump(), json.dump());  // nothing lost, nothing added (NaN dumps as null)
  EXPECT_EQ(read.steps, 123456789012);
  EXPECT_TRUE(read.finished());
  ASSERT_TRUE(read.force_chains && read.lab && read.fabric && read.fabric->final && read.checks);
  EXPECT_EQ(read.force_chains->chains, 7);
  EXPECT_EQ(read.lab->normal_stiffness, 1e6);
  ASSERT_TRUE(read.lab->stress_path);
  EXPECT_TRUE(std::isnan(read.lab->stress_path->tau[1]));  // NaN is written as null, read as NaN
  EXPECT_TRUE(json["lab"]["stress_path"]["tau"][1].is_null());
  EXPECT_EQ(read.fabric->final->tensor[5], 6.0);
  EXPECT_EQ(read.stages.at("shear").steps, 42);
  EXPECT_EQ(read.model_range.worst_stage, "shear");
  EXPECT_EQ(read.checks->lower_box_force_x_mean, -9.9);
  // A figure nobody set is NaN, and is written as null.
  EXPECT_TRUE(json["dilation_final"].is_null());
  EXPECT_TRUE(std::isnan(read.dilation_final));
}

TEST(RunSummarySchema, AbsentBlocksAreLeftOutAndReadBackEmpty) {
  report::RunSummary interrupted = full_summary();
  interrupted.interrupted = true;
  interrupted.force_chains.reset();
  interrupted.fabric->final.reset();
  const nlohmann::json json = report::summary_json(interrupted);
  EXPECT_FALSE(json.contains("force_chains"));
  EXPECT_FALSE(json["fabric"].contains("final"));
  const report::RunSummary read = report::parse_run_summary(json);
  EXPECT_FALSE(read.force_chains);
  EXPECT_FALSE(read.fabric->final);
  EXPECT_FALSE(read.finished());

  report::RunSummary free;
  free.protocol = "free";
  free.interrupted = false;
  free.max_overlap_ratio_p99 = 0.01;
  const nlohmann::json free_json = report::summary_json(free);
  EXPECT_FALSE(free_json.contains("mu_b_mean"));  // the direct-shear block is not a free run's
  EXPECT_FALSE(free_json.contains("stages"));
  EXPECT_EQ(free_json["max_overlap_ratio_p99"], 0.01);
}

TEST(RunSummarySchema, TheCommittedQuickRunReadsBackToTheSameJson) {
  // Every key `shearbox run` writes is in the schema: the committed summary survives a read and
  // a write unchanged (a key the schema lacked would be dropped).
  const nlohmann::json committed =
      nlohmann::json::parse(read_text(SHEARBOX_SOURCE_DIR "/results/quick/summary.json"));
  EXPECT_EQ(report::summary_json(report::parse_run_summary(committed)), committed);
}

TEST(RunSummarySchema, ASummaryWithoutInterruptedOrOfAnotherTypeIsNotFinished) {
  EXPECT_FALSE(report::parse_run_summary(nlohmann::json::object()).finished());
  EXPECT_FALSE(report::parse_run_summary({{"interrupted", "no"}}).finished());
  EXPECT_FALSE(report::parse_run_summary(nlohmann::json::array()).finished());
  EXPECT_TRUE(report::parse_run_summary({{"interrupted", false}}).finished());
}

TEST(RunFinished, OnlyAReadableSummarySayingNotInterrupted) {
  const TempDirectory directory("run_finished");
  const fs::path& dir = directory.path();
  EXPECT_FALSE(study::run_finished(dir));  // no summary
  write_file(dir / "summary.json", "{\"interrupted\": false");  // cut
  EXPECT_FALSE(study::run_finished(dir));
  write_file(dir / "summary.json", "{\"interrupted\": true}");
  EXPECT_FALSE(study::run_finished(dir));
  write_file(dir / "summary.json", "{\"mu_b_mean\": 0.5}");
  EXPECT_FALSE(study::run_finished(dir));
  write_file(dir / "summary.json", "{\"interrupted\": false}");
  EXPECT_TRUE(study::run_finished(dir));
}

TEST(CsvTable, AMissingOrEmptyFileIsAnEmptyTable) {
  const TempDirectory directory("csv_empty");
  EXPECT_TRUE(study::read_csv(directory.path() / "none.csv").header.empty());
  write_file(directory.path() / "empty.csv", "");
  const study::CsvTable empty = study::read_csv(directory.path() / "empty.csv");
  EXPECT_TRUE(empty.header.empty());
  EXPECT_TRUE(empty.rows.empty());
  write_file(directory.path() / "header.csv", "a,b\n");
  const study::CsvTable header = study::read_csv(directory.path() / "header.csv");
  EXPECT_EQ(header.header, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(header.rows.empty());
}

TEST(CsvTable, ACutLastRowIsKeptButNotComplete) {
  const TempDirectory directory("csv_cut");
  write_file(directory.path() / "series.csv", "stage,x_star,z_star,mu_b\nshear,0.1,0.0,0.5\nshear,0.2,0.0,0.6\nshear,0.3");
  const study::CsvTable table = study::read_csv(directory.path() / "series.csv");
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_TRUE(table.complete(table.rows[1]));
  EXPECT_FALSE(table.complete(table.rows[2]));
  // The shear curve takes the complete rows only.
  const report::ShearCurve curve = study::read_shear_curve(directory.path());
  EXPECT_EQ(curve.x_star, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(curve.mu_b, (std::vector<double>{0.5, 0.6}));
  EXPECT_EQ(study::read_run_folder(directory.path()).series_rows, 3);
}

TEST(CsvTable, QuotedCellsHoldCommasAndQuotes) {
  const TempDirectory directory("csv_quoted");
  write_file(directory.path() / "table.csv", "member,/a/b,seed\np00_seed1,\"x, \"\"y\"\"\",1\np00_seed2,,2\n");
  const study::CsvTable table = study::read_csv(directory.path() / "table.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"p00_seed1", "x, \"y\"", "1"}));
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"p00_seed2", "", "2"}));
  EXPECT_EQ(*table.column("seed"), 2u);
  EXPECT_FALSE(table.column("mu_b"));
  try {
    table.required_column("mu_b");
    FAIL() << "no throw";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("table.csv: no column \"mu_b\""), std::string::npos) << error.what();
  }
}

TEST(CsvTable, NumbersReadNanAndInfAndAnEmptyCellIsNan) {
  EXPECT_EQ(study::csv_number("1.5e-3"), 1.5e-3);
  EXPECT_TRUE(std::isnan(study::csv_number("nan")));
  EXPECT_TRUE(std::isinf(study::csv_number("-inf")));
  EXPECT_TRUE(std::isnan(study::csv_number("")));
  EXPECT_TRUE(std::isnan(study::csv_number("shear")));
}

TEST(Interpolate, LinearInsideNanOutsideAndRepeatedXTakeTheLater) {
  const std::vector<double> x{0.0, 1.0, 1.0, 3.0}, y{0.0, 1.0, 5.0, 7.0};
  EXPECT_DOUBLE_EQ(report::interpolate(x, y, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(report::interpolate(x, y, 0.0), 0.0);  // the ends belong to the curve
  EXPECT_DOUBLE_EQ(report::interpolate(x, y, 3.0), 7.0);
  EXPECT_DOUBLE_EQ(report::interpolate(x, y, 1.0), 1.0);  // at a repeated x: the first of them
  EXPECT_DOUBLE_EQ(report::interpolate(x, y, 2.0), 6.0);  // past it: from the last of them
  EXPECT_TRUE(std::isnan(report::interpolate(x, y, -0.1)));
  EXPECT_TRUE(std::isnan(report::interpolate(x, y, 3.1)));
  EXPECT_TRUE(std::isnan(report::interpolate({}, {}, 0.0)));
}

}  // namespace
