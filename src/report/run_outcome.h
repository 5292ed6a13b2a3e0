// What a `shearbox run` left, as the writers of compare, tradeoff and stress take it: its folder
// read back (summary.json, the shear curve of series.csv) and how its process ended. The study
// layer (study/run_folder.h) starts the runs and fills these.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/run_summary.h"
#include "report/shear_curve.h"

namespace shearbox::report {

struct RunFolder {
  std::filesystem::path directory;
  std::optional<RunSummary> summary;  // summary.json; empty when absent or not JSON
  ShearCurve shear;        // empty without a series or before shear
  std::int64_t series_rows = 0;  // every row of series.csv, all stages
  bool series_has_nan = false;   // a cell of series.csv reads nan or inf
};

struct RunOutcome {
  int exit_code = -1;     // the run's (README "Exit codes"); -1 if a signal ended it
  bool timed_out = false;
  double wall_time_s = 0.0;  // of the process
  std::string command;       // the command line, for reports
  std::string error_text;    // its stderr (kept in OUT/stderr.txt too)
  RunFolder folder;

  // The run ended with exit 0 and its summary says it finished.
  bool finished() const { return exit_code == 0 && folder.summary && folder.summary->finished(); }
};

// A command line for a report: arguments with spaces or shell characters single-quoted.
std::string shell_command(const std::vector<std::string>& argv);

}  // namespace shearbox::report
