#include "study/process_pool.h"

#include <csignal>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

namespace shearbox::study {

void run_pool(const std::vector<ProcessTask>& tasks, int jobs, const std::atomic<int>* stop,
              const PoolCallbacks& callbacks) {
  struct Running {
    std::size_t task = 0;
    report::RunningProcess process;
  };
  const auto stopped = [stop] { return stop != nullptr && stop->load() != 0; };
  std::vector<Running> running;
  std::size_t next = 0;
  bool forwarded = false;
  while (next < tasks.size() || !running.empty()) {
    if (stopped() && !forwarded) {
      for (const Running& child : running) kill(child.process.pid, stop->load());
      forwarded = true;
    }
    if (!stopped() && next < tasks.size() && running.size() < static_cast<std::size_t>(jobs)) {
      const std::size_t t = next++;
      if (callbacks.on_start) callbacks.on_start(t);
      try {
        running.push_back({t, report::start_process(tasks[t].argv, tasks[t].options)});
      } catch (const std::runtime_error& error) {
        throw std::runtime_error(tasks[t].name.empty() ? error.what() : tasks[t].name + ": " + error.what());
      }
      continue;
    }
    if (stopped() && running.empty()) break;
    bool reaped = false;
    for (auto child = running.begin(); child != running.end();) {
      const std::optional<report::ProcessResult> result = report::poll_process(child->process);
      if (!result) {
        ++child;
        continue;
      }
      const std::size_t t = child->task;
      child = running.erase(child);
      reaped = true;
      if (callbacks.on_done) callbacks.on_done(t, *result);
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace shearbox::study
