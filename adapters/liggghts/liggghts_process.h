// Runs LIGGGHTS as a separate process (the GPL stays at arm's length: shearbox never links
// libliggghts), on one rank or under an MPI launcher, with its progress on stderr.
#pragma once

#include <filesystem>
#include <string>

#include "core/engine.h"

namespace shearbox::liggghts {

// LIGGGHTS stopped with an error, crashed or exited non-zero: shearbox exit 3. The message holds
// LIGGGHTS's own error line and the deck's path.
class LiggghtsFailure : public protocol::NumericalFailure {
 public:
  using protocol::NumericalFailure::NumericalFailure;
};

struct LaunchOptions {
  int ranks = 1;       // MPI ranks; > 1 runs under `mpirun -np N` (with --allow-run-as-root as root)
  std::string mpirun;  // a launcher command line replacing `mpirun -np N` (a hostfile, srun ...); empty: none
  std::string executable = "liggghts";
};

// Runs `deck` in its folder, LIGGGHTS's screen output going to the log file there; prints each
// stage and, on a terminal, the simulated time as it goes. Returns the wall time, s.
double run_liggghts(const LaunchOptions& launch, const std::filesystem::path& deck, const std::filesystem::path& log);

}  // namespace shearbox::liggghts
