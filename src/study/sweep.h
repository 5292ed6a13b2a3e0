// `shearbox sweep STUDY --out DIR [--jobs N]`: every member of a study (a point of overrides on one
// packing) as its own `shearbox run` into DIR/members/NAME, N at a time, then DIR/table.csv and
// DIR/report.md. Under mpirun (built with MPI) the members are dealt round-robin over the ranks;
// DIR must then be on a file system every rank sees, and rank 0 writes the table and the report.
//
// Resume: a member folder is finished iff it holds summary.json with "interrupted" false; running
// the same sweep into the same DIR again skips the finished members and continues the unfinished
// ones with `shearbox run --resume` (from their last checkpoint, from the start without one).
// DIR/sweep.json records the members' arguments, so a DIR made by another study is refused
// instead of mixed.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace shearbox::study {

struct SweepRequest {
  std::string study_path;
  std::string out_directory;
  int jobs = 1;        // members at the same time (per MPI rank)
  bool force = false;  // rerun the members whose scene changed since they ran
  std::vector<std::string> backends;  // the names `shearbox run --backend` accepts (the study's /backend)
};

// Runs the sweep; `stop` is the interrupt flag (a signal's number, or 0). Returns the exit code:
// 0, kExitMembersFailed when a member failed, 128 + the signal when interrupted. Throws
// scene::SceneError for a bad study or member scene, std::invalid_argument for a refused DIR.
int run_sweep(const SweepRequest& request, const std::atomic<int>& stop);

}  // namespace shearbox::study
