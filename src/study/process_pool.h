// The one pool of child processes: a sweep's members, and the runs compare, tradeoff and stress
// start (one at a time). Tasks start in order, at most `jobs` at once; each is polled with
// report::poll_process, so a task's time limit applies however many run.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "report/subprocess.h"

namespace shearbox::study {

struct ProcessTask {
  std::string name;                // prefixes its errors ("member p00_seed1"); may be empty
  std::vector<std::string> argv;   // argv[0]: the program
  report::ProcessOptions options;  // streams, time limit, die_with_parent
};

struct PoolCallbacks {
  std::function<void(std::size_t task)> on_start;  // before task starts (may be empty)
  std::function<void(std::size_t task, const report::ProcessResult&)> on_done;  // after it ends, in the order they end
};

// Runs `tasks`, `jobs` at a time. When `stop` (if given) turns non-zero (a signal's number) the
// signal is forwarded once to the running children, no other task starts, and the call returns
// when those have ended; the tasks never started get no callback. Throws std::runtime_error
// ("NAME: ..." when the task has a name) when a task cannot be started.
void run_pool(const std::vector<ProcessTask>& tasks, int jobs, const std::atomic<int>* stop,
              const PoolCallbacks& callbacks);

}  // namespace shearbox::study
