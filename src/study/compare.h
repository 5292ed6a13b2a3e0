// `shearbox compare SCENE --backends dem,bullet --out DIR`: the scene's direct shear test on each
// engine, from one packing (default) or from each engine's own, with the elementary cases of
// each engine; the report is DIR/report.md (report/compare_report.h). Each engine runs as a
// child `shearbox run` into DIR/runs/BACKEND, so a failure stays in its folder.
// With `--seeds N` every engine pours its own packing on seeds 1..N (DIR/runs/BACKEND-seedK) and
// the report gives each figure's mean, spread and the engines' differences with Welch's interval:
// the way to bring in LIGGGHTS, which cannot shear another engine's packing.
#pragma once

#include <string>
#include <vector>

#include "study/elementary_runner.h"

namespace shearbox::study {

struct CompareRequest {
  std::string scene_path;
  std::vector<std::string> backends{"dem", "bullet"};
  std::string out_directory;
  bool own_packing = false;
  bool skip_elementary = false;
  bool skip_snapshot = false;
  int threads = 0;
  int seeds = 0;  // > 0: own pours on seeds 1..seeds
  std::vector<std::string> overrides;
  ElementaryRunner elementary;  // the elementary cases of a backend (the CLI builds the engines)
};

// Runs the engines and writes DIR/report.md and DIR/compare.json; returns the exit code (3 when a run failed).
int run_compare(const CompareRequest& request);

}  // namespace shearbox::study
