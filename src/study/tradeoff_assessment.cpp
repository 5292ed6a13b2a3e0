#include "study/tradeoff_assessment.h"

#include <algorithm>
#include <cmath>

namespace shearbox::study {

using report::kTradeoffMetrics;
using report::kTradeoffRelativeTolerance;
using report::MetricError;
using report::RunOutcome;
using report::SettingAssessment;
using report::TradeoffSettingRuns;

namespace {

struct Sample {
  double mean = NAN, spread = NAN;
};

// Mean and sample standard deviation (n - 1) of the finite values; spread NaN below two.
Sample sample_of(const std::vector<double>& values) {
  std::vector<double> finite;
  for (const double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  Sample s;
  if (finite.empty()) return s;
  double sum = 0.0;
  for (const double v : finite) sum += v;
  s.mean = sum / static_cast<double>(finite.size());
  if (finite.size() < 2) return s;
  double squares = 0.0;
  for (const double v : finite) squares += (v - s.mean) * (v - s.mean);
  s.spread = std::sqrt(squares / static_cast<double>(finite.size() - 1));
  return s;
}

// A figure of every run of the setting that finished.
std::vector<double> finished_values(const TradeoffSettingRuns& setting, double (*value)(const report::RunSummary&)) {
  std::vector<double> values;
  for (const RunOutcome& run : setting.runs)
    if (run.finished()) values.push_back(value(*run.folder.summary));
  return values;
}

// kTradeoffMetrics, in its order.
constexpr double (*kMetricValues[])(const report::RunSummary&) = {
    [](const report::RunSummary& s) { return s.mu_b_mean; },
    [](const report::RunSummary& s) { return s.mu_b_peak; },
    [](const report::RunSummary& s) { return s.dilation_final; },
};
static_assert(std::size(kMetricValues) == std::size(kTradeoffMetrics));

}  // namespace

std::vector<SettingAssessment> assess_tradeoff(const std::vector<TradeoffSettingRuns>& settings, std::size_t reference) {
  std::vector<Sample> reference_samples;
  for (const auto value : kMetricValues)
    reference_samples.push_back(sample_of(finished_values(settings.at(reference), value)));
  std::vector<SettingAssessment> assessments;
  for (const TradeoffSettingRuns& setting : settings) {
    SettingAssessment a;
    a.name = setting.setting.name;
    a.backend = setting.setting.backend;
    a.runs = static_cast<int>(setting.runs.size());
    for (const RunOutcome& run : setting.runs) a.finished += run.finished() ? 1 : 0;
    a.wall_time_s = sample_of(finished_values(setting, [](const report::RunSummary& s) { return s.wall_time_s; })).mean;
    a.within_tolerance = a.finished == a.runs && a.runs > 0;
    for (std::size_t m = 0; m < std::size(kTradeoffMetrics); ++m) {
      const Sample s = sample_of(finished_values(setting, kMetricValues[m]));
      const Sample& ref = reference_samples[m];
      MetricError e;
      e.mean = s.mean;
      e.spread = s.spread;
      e.error = std::abs(s.mean - ref.mean);
      e.tolerance = std::max(std::isnan(ref.spread) ? 0.0 : ref.spread, kTradeoffRelativeTolerance * std::abs(ref.mean));
      const double normalised = e.tolerance > 0.0 ? e.error / e.tolerance : NAN;
      a.worst_normalised_error = std::isnan(normalised) ? NAN : std::max(a.worst_normalised_error, normalised);
      if (!(e.error <= e.tolerance)) a.within_tolerance = false;  // NaN fails too
      a.metrics.push_back(e);
    }
    assessments.push_back(a);
  }
  return assessments;
}

}  // namespace shearbox::study
