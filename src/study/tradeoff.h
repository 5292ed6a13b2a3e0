// `shearbox tradeoff SCENE --backend dem,bullet --out DIR`: each backend's accuracy knobs against
// wall time, every setting on --seeds packings, errors against the finest DEM run and its noise
// floor (report/tradeoff_report.h). Every run is a child `shearbox run` in DIR/runs/SETTING/seed-K;
// the single-precision Bullet setting runs `shearbox-float32` when it is beside this executable.
#pragma once

#include <string>
#include <vector>

namespace shearbox::study {

struct TradeoffRequest {
  std::string scene_path;
  std::vector<std::string> backends{"dem", "bullet"};
  std::string out_directory;
  int seeds = 3;
  double reference_fraction = 0.02;
  std::vector<std::string> only;  // setting names to run (the reference always runs)
  int threads = 0;
  double time_limit_s = 1800.0;
  std::vector<std::string> overrides;
};

// Runs every setting on every seed, assesses them and writes DIR/report.md; returns the exit code.
int run_tradeoff(const TradeoffRequest& request);

}  // namespace shearbox::study
