// Child processes for the commands that drive other programs (gnuplot, POV-Ray, and shearbox
// itself for compare / tradeoff / stress): fork and exec, wait, an optional time limit.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shearbox::report {

struct ProcessOptions {
  std::filesystem::path working_directory;  // empty = the caller's
  std::filesystem::path stdout_path;        // empty = inherited
  std::filesystem::path stderr_path;        // empty = inherited
  bool append_output = false;      // append to stdout_path / stderr_path instead of truncating
  bool stderr_to_stdout = false;   // stderr goes where stdout goes (stderr_path ignored)
  bool stdin_from_null = false;    // stdin reads /dev/null
  double time_limit_s = 0.0;  // 0 = none; past it SIGTERM, then SIGKILL 10 s later
  // The child gets SIGKILL when this process ends, however it ends (a sweep killed with -9
  // leaves no member writing on): prctl(PR_SET_PDEATHSIG) between fork and exec.
  bool die_with_parent = false;
};

struct ProcessResult {
  int exit_code = -1;        // the child's exit status; -1 if a signal ended it
  int signal = 0;            // the signal that ended it, 0 if it exited
  bool timed_out = false;    // the time limit was reached and the child was signalled
  double wall_time_s = 0.0;  // from spawn to exit
};

// Starts argv[0] (looked up in PATH unless it contains a '/') with arguments argv[1...] and
// returns at once with its pid (time_limit_s does not apply: the caller waits). Throws
// std::runtime_error naming the program if it cannot be started.
pid_t spawn_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// A child started by start_process, with what its time limit needs.
struct RunningProcess {
  pid_t pid = 0;
  std::string program;             // argv[0] as given
  std::chrono::steady_clock::time_point start;
  double time_limit_s = 0.0;       // 0 = none
  bool terminated = false;         // SIGTERM sent at the time limit
};

// spawn_process, remembering the start and the time limit.
RunningProcess start_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// Reaps the child if it has ended (without waiting), else applies its time limit (SIGTERM past
// it, SIGKILL 10 s later) and returns nullopt. The one wait of every child: run_process and the
// study layer's pool both poll with it. Throws std::runtime_error if waitpid fails, or (exit 127
// of a program looked up in PATH) when the program could not be started.
std::optional<ProcessResult> poll_process(RunningProcess& process);

// start_process, then polls the child every 20 ms until it ends.
// Throws std::runtime_error naming the program if it cannot be started (e.g. not installed).
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// The running executable (/proc/self/exe), to start another shearbox command.
std::filesystem::path current_executable();

}  // namespace shearbox::report
