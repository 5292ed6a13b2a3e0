// `shearbox stress --out DIR [--scene SCENE]`: the scene and the elementary cases at the edges of
// the input range on each backend (report/stress_report.h). Each case is one `--set` change of
// the scene run as a child `shearbox run` in DIR/runs/CASE-BACKEND, and the elementary cases with
// the same change (where it applies) in this process.
//
// Time step cases, relative to the DEM's stability limit dt_crit of the scene (README "Time
// step"): 0.5 and 0.9 as time_step_fraction; 1.1 as an explicit time_step with force_time_step
// (the scene format's override), and once without it, which must be refused (exit 2). Bullet has
// no such limit: its cases run at the same absolute steps (f x the DEM's dt_crit).
#pragma once

#include <string>
#include <vector>

#include "study/elementary_runner.h"

namespace shearbox::study {

struct StressRequest {
  std::string scene_path = "scenes/quick.json";
  std::vector<std::string> backends{"dem", "bullet"};
  std::string out_directory;
  std::vector<std::string> only;  // case names
  bool skip_elementary = false;
  double time_limit_s = 900.0;
  int threads = 0;
  std::vector<std::string> overrides;
  ElementaryRunner elementary;  // the elementary cases of a backend (the CLI builds the engines)
};

// Runs every case on every backend and writes DIR/report.md and DIR/stress.json; returns the exit code.
int run_stress(const StressRequest& request);

}  // namespace shearbox::study
