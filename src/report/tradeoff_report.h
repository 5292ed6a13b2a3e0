// The report of `shearbox tradeoff`: accuracy knobs of each backend against wall time.
//
// Every setting runs on the same N packings (scene seeds 1..N). For each of mu_b_mean, mu_b_peak
// and dilation_final a setting's error is |mean over seeds - the reference's mean over seeds|;
// the noise floor is the sample standard deviation of the reference over its seeds (the spread
// between packings: a changed step changes a chaotic trajectory, so no setting can be closer to
// the reference than that). A setting is within tolerance when every error is at most
// max(noise floor, 5 % of |reference mean|) and every run finished; the cheapest such setting
// (mean wall time) of each backend is the recommendation.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/run_outcome.h"

namespace shearbox::report {

struct TradeoffSetting {
  std::string name;         // e.g. "dem-f0.05"
  std::string backend;      // "dem" or "bullet"
  std::string description;  // what it changes
  std::vector<std::string> overrides;  // --set POINTER=VALUE
  bool float32 = false;                // run by shearbox-float32
};

struct TradeoffSettingRuns {
  TradeoffSetting setting;
  std::vector<RunOutcome> runs;  // one per seed, in seed order
};

inline constexpr const char* kTradeoffMetrics[] = {"mu_b_mean", "mu_b_peak", "dilation_final"};
inline constexpr double kTradeoffRelativeTolerance = 0.05;

struct MetricError {
  double mean = 0.0;    // over the seeds that finished
  double spread = 0.0;  // sample standard deviation over them
  double error = 0.0;   // |mean - reference mean|
  double tolerance = 0.0;  // max(noise floor, 5 % |reference mean|)
};

struct SettingAssessment {
  std::string name, backend;
  double wall_time_s = 0.0;  // mean over the seeds that finished
  int finished = 0, runs = 0;
  std::vector<MetricError> metrics;  // in kTradeoffMetrics order
  bool within_tolerance = false;
  double worst_normalised_error = 0.0;  // max over metrics of error / tolerance
};

struct TradeoffInputs {
  std::string scene_path;
  std::string command_line;
  std::vector<TradeoffSettingRuns> settings;
  std::vector<SettingAssessment> assessments;  // one per setting (study::assess_tradeoff)
  std::size_t reference = 0;
  std::vector<std::uint64_t> seeds;
  std::string float32_note;  // whether the single-precision executable was found
};

// DIR/report.md, DIR/tradeoff.json, DIR/pareto_mu_b_mean.png, DIR/pareto_worst.png.
void write_tradeoff_report(const std::filesystem::path& directory, const TradeoffInputs& inputs);

}  // namespace shearbox::report
