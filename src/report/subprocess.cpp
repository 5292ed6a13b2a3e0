#include "report/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace shearbox::report {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// posix_spawn's file actions, released on every path out.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

}  // namespace

pid_t spawn_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  if (argv.empty()) throw std::invalid_argument("spawn_process: no program given");
  const std::string& program = argv.front();
  FileActions actions;
  if (!options.working_directory.empty())
    posix_spawn_file_actions_addchdir_np(actions.get(), options.working_directory.c_str());
  if (options.stdin_from_null) posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const int output_flags = O_WRONLY | O_CREAT | (options.append_output ? O_APPEND : O_TRUNC);
  if (!options.stdout_path.empty())
    posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, options.stdout_path.c_str(), output_flags, 0644);
  if (options.stderr_to_stdout)
    posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
  else if (!options.stderr_path.empty())
    posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, options.stderr_path.c_str(), output_flags, 0644);

  std::vector<char*> arguments;
  for (const std::string& argument : argv) arguments.push_back(const_cast<char*>(argument.c_str()));
  arguments.push_back(nullptr);

  pid_t child = 0;
  const bool use_path = program.find('/') == std::string::npos;
  const int spawn_error = use_path
                              ? posix_spawnp(&child, program.c_str(), actions.get(), nullptr, arguments.data(), environ)
                              : posix_spawn(&child, program.c_str(), actions.get(), nullptr, arguments.data(), environ);
  if (spawn_error != 0)
    throw std::runtime_error("cannot start " + program + ": " + std::strerror(spawn_error) +
                             (spawn_error == ENOENT ? " (is it installed? see scripts/setup.sh)" : ""));
  return child;
}

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  const auto start = Clock::now();
  const pid_t child = spawn_process(argv, options);
  const std::string& program = argv.front();
  const bool use_path = program.find('/') == std::string::npos;
  ProcessResult result;
  int status = 0;
  bool terminated = false;
  while (true) {
    const pid_t done = waitpid(child, &status, options.time_limit_s > 0.0 ? WNOHANG : 0);
    if (done == child) break;
    if (done < 0 && errno != EINTR) throw std::runtime_error("waiting for " + program + ": " + std::strerror(errno));
    if (options.time_limit_s <= 0.0) continue;
    const double elapsed = seconds_since(start);
    if (!terminated && elapsed > options.time_limit_s) {
      kill(child, SIGTERM);  // shearbox stops after the step under way and writes its summary
      terminated = true;
      result.timed_out = true;
    } else if (terminated && elapsed > options.time_limit_s + 10.0) {
      kill(child, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  result.wall_time_s = seconds_since(start);
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
    // posix_spawnp reports exec failures as exit code 127 of the child.
    if (result.exit_code == 127 && use_path)
      throw std::runtime_error("cannot start " + program + " (exit 127: not found? see scripts/setup.sh)");
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

std::filesystem::path current_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

}  // namespace shearbox::report
