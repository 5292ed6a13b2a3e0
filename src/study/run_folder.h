// A `shearbox run` as a child process and the folder it leaves (README "Exit codes and outputs"):
// what compare, tradeoff and stress start and read back. Each run is a normal run folder, so a
// failed run is isolated and can be inspected or rerun by hand.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/run_outcome.h"

namespace shearbox::study {

using report::RunFolder;
using report::RunOutcome;

// DIRECTORY/summary.json read through the summary's schema (report/run_summary.h); empty when it
// is absent or not JSON.
std::optional<report::RunSummary> read_summary(const std::filesystem::path& directory);

// The one "is this run finished" check (README "The --out folder"): the folder holds a readable
// summary.json with "interrupted": false.
bool run_finished(const std::filesystem::path& directory);

// The shear stage of DIRECTORY/series.csv (its complete rows with stage "shear"); empty without
// the file or its columns stage, x_star, z_star, mu_b.
report::ShearCurve read_shear_curve(const std::filesystem::path& directory);

// Reads what there is: a missing file is an empty part, not an error.
RunFolder read_run_folder(const std::filesystem::path& directory);

// The backend that is a separate program (adapters/liggghts): `shearbox run` hands it the whole
// run; it has no in-process Engine (no elementary cases) and cannot shear another engine's packing.
inline constexpr const char* kLiggghtsBackend = "liggghts";

struct RunRequest {
  std::filesystem::path executable;  // a shearbox executable
  std::string scene;                 // scene file
  std::string backend = "dem";
  std::filesystem::path out;         // a fresh folder (runs are started with --force)
  std::vector<std::string> overrides;   // POINTER=VALUE, each passed as --set
  std::vector<std::string> arguments;   // further options of `run` (--save-state F, --threads N, ...)
  double time_limit_s = 0.0;            // 0 = none; past it the run is interrupted (exit 143)
};

// `--threads N` for N > 0, nothing for 0 (the scene's own): what a study passes to each of its runs.
std::vector<std::string> threads_arguments(int threads);
// Appends the options a study hands on to its runs, as its own command line repeats them:
// threads_arguments(threads), then `--set P=V` for each override.
void append_run_options(std::vector<std::string>& argv, int threads, const std::vector<std::string>& overrides);

// Runs `EXECUTABLE run SCENE --backend B --out OUT --force [--set ...] [ARGUMENTS]`, stdout and
// stderr into OUT/stdout.txt and OUT/stderr.txt, and reads the folder back.
RunOutcome run_shearbox(const RunRequest& request);

}  // namespace shearbox::study
