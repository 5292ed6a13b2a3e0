// The report of `shearbox stress`: the scene (and the elementary cases) at the edges of the input
// range, on each backend. Per case: finished or not, exit code, NaN, the largest overlap ratio
// and the largest per-stage 99th percentile, the model-range flags of summary.json, the result
// (mu_b_mean, dilation_final), and from the elementary cases the worst error and the energy
// drift of an elastic impact (e = 1: KE after / KE before - 1 = e_measured^2 - 1).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "protocol/elementary_cases.h"
#include "report/run_outcome.h"

namespace shearbox::report {

struct StressCaseResult {
  std::string name;         // e.g. "sigma-5000kPa"
  std::string description;  // the change, in words
  std::string backend;
  RunOutcome run;
  std::vector<protocol::ElementaryResult> elementary;  // empty if not run for this case
  std::string elementary_note;  // why not, or how the elementary cases were changed
};

// Figures of one case, as the report gives them.
struct StressFigures {
  bool finished = false;       // exit 0 and not interrupted
  bool nan = false;            // a NaN in series.csv or named by the failure
  double max_overlap = NAN;    // summary max_overlap_ratio
  double max_p99 = NAN;        // largest per-stage max_overlap_ratio_p99 (free: the run's)
  bool out_of_model_range = false;  // summary model_range: either flag
  double mu_b_mean = NAN, dilation_final = NAN;
  double elementary_worst_error = NAN;  // over the finished elementary cases
  int elementary_failed = 0;
  double energy_drift = NAN;  // of the e = 1 drop, if run
  std::string message;        // the run's first "error:" or "warning:" line
};
StressFigures stress_figures(const StressCaseResult& result);

struct StressInputs {
  std::string scene_path;
  std::string command_line;
  std::string time_step_note;  // how the time-step cases were set
  std::vector<StressCaseResult> cases;
};

// DIR/report.md and DIR/stress.json.
void write_stress_report(const std::filesystem::path& directory, const StressInputs& inputs);

}  // namespace shearbox::report
