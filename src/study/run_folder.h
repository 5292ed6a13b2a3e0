// A `shearbox run` as a child process and the folder it leaves (README "Exit codes and outputs"):
// what compare, tradeoff and stress start and read back. Each run is a normal run folder, so a
// failed run is isolated and can be inspected or rerun by hand.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report/shear_curve.h"

namespace shearbox::report {

struct RunFolder {
  std::filesystem::path directory;
  bool has_summary = false;
  nlohmann::json summary;  // summary.json (null when absent)
  ShearCurve shear;        // empty without a series or before shear
  std::int64_t series_rows = 0;  // every row of series.csv, all stages
  bool series_has_nan = false;   // a cell of series.csv reads nan or inf
};

// Reads what there is: a missing file is an empty part, not an error.
RunFolder read_run_folder(const std::filesystem::path& directory);

struct RunRequest {
  std::filesystem::path executable;  // a shearbox executable
  std::string scene;                 // scene file
  std::string backend = "dem";
  std::filesystem::path out;         // a fresh folder (runs are started with --force)
  std::vector<std::string> overrides;   // POINTER=VALUE, each passed as --set
  std::vector<std::string> arguments;   // further options of `run` (--save-state F, --threads N, ...)
  double time_limit_s = 0.0;            // 0 = none; past it the run is interrupted (exit 143)
};

struct RunOutcome {
  int exit_code = -1;     // the run's (README "Exit codes"); -1 if a signal ended it
  bool timed_out = false;
  double wall_time_s = 0.0;  // of the process
  std::string command;       // the command line, for reports
  std::string error_text;    // its stderr (kept in OUT/stderr.txt too)
  RunFolder folder;
};

// Runs `EXECUTABLE run SCENE --backend B --out OUT --force [--set ...] [ARGUMENTS]`, stdout and
// stderr into OUT/stdout.txt and OUT/stderr.txt, and reads the folder back.
RunOutcome run_shearbox(const RunRequest& request);

// A number of a summary by JSON pointer ("/stages/shear/steps"), NaN when absent or not a number.
double summary_number(const nlohmann::json& summary, const std::string& pointer);

// A command line for a report: arguments with spaces or shell characters single-quoted.
std::string shell_command(const std::vector<std::string>& argv);

}  // namespace shearbox::report
