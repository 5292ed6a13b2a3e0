// The report of `shearbox compare`: the same direct shear test on several engines, against the
// first one (the reference), plus the elementary cases of each engine. Writes DIR/report.md,
// DIR/compare.json (the same figures, for scripts and tests) and the charts mu_b.png, z_star.png.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "protocol/elementary_cases.h"
#include "report/run_outcome.h"

namespace shearbox::report {

struct CompareBackendRun {
  std::string backend;
  RunOutcome run;                                     // its direct shear run
  std::vector<protocol::ElementaryResult> elementary;  // empty if skipped (or the engine has no Engine: liggghts)
  // --seeds N: the runs of seeds 1..N, each on the engine's own pour (`run` is the first of them).
  std::vector<RunOutcome> seed_runs;
};

struct CompareInputs {
  std::string scene_path;
  std::string command_line;  // how the report was made
  bool shared_packing = true;  // both engines sheared the packing of `packing_run`; else their own
  std::optional<RunOutcome> packing_run;  // the DEM run that grew and loaded the shared packing
  std::vector<CompareBackendRun> backends;  // the first is the reference
  int seeds = 0;  // > 0: each engine poured its own packing on seeds 1..seeds (CompareBackendRun::seed_runs)
  std::string snapshot_png;   // file name in the report's folder; empty if none
  std::string snapshot_note;  // what the picture shows, or why there is none
};

// RMS of other - reference over the reference's points inside both curves' x* range (the other
// interpolated linearly in x*), for mu_b and z*. NaN without a common range.
struct CurveDifference {
  double mu_b_rms = 0.0;
  double z_star_rms = 0.0;
  std::int64_t points = 0;
};
CurveDifference curve_difference(const ShearCurve& reference, const ShearCurve& other);

void write_compare_report(const std::filesystem::path& directory, const CompareInputs& inputs);

}  // namespace shearbox::report
