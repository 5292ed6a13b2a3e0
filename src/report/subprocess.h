// Child processes for the commands that drive other programs (gnuplot, POV-Ray, and shearbox
// itself for compare / tradeoff / stress): posix_spawn, wait, an optional time limit.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shearbox::report {

struct ProcessOptions {
  std::filesystem::path working_directory;  // empty = the caller's
  std::filesystem::path stdout_path;        // empty = inherited
  std::filesystem::path stderr_path;        // empty = inherited
  double time_limit_s = 0.0;  // 0 = none; past it SIGTERM, then SIGKILL 10 s later
};

struct ProcessResult {
  int exit_code = -1;        // the child's exit status; -1 if a signal ended it
  int signal = 0;            // the signal that ended it, 0 if it exited
  bool timed_out = false;    // the time limit was reached and the child was signalled
  double wall_time_s = 0.0;  // from spawn to exit
};

// Runs argv[0] (looked up in PATH unless it contains a '/') with arguments argv[1...].
// Throws std::runtime_error naming the program if it cannot be started (e.g. not installed).
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// The running executable (/proc/self/exe), to start another shearbox command.
std::filesystem::path current_executable();

}  // namespace shearbox::report
