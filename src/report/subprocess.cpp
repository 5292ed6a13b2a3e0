#include "report/subprocess.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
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

// argv[0] as a path: itself if it holds a '/', else the first executable of that name in PATH
// (looked up here, in the parent, so the child only execs).
std::string resolve_program(const std::string& program) {
  if (program.find('/') != std::string::npos) return std::filesystem::absolute(program).string();
  const char* path = std::getenv("PATH");
  std::string folders = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t begin = 0; begin <= folders.size();) {
    const std::size_t end = std::min(folders.find(':', begin), folders.size());
    const std::string folder = end > begin ? folders.substr(begin, end - begin) : std::string(".");
    const std::string candidate = folder + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  throw std::runtime_error("cannot start " + program + ": not found in PATH (is it installed? see scripts/setup.sh)");
}

// The child's side of a fork: only async-signal-safe calls until exec (the parent may have
// threads). Exits 127 when it cannot start, as posix_spawn's children do.
[[noreturn]] void exec_in_child(char* const* arguments, const ProcessOptions& options, pid_t parent) {
  // Asked first, then checked: a parent that died before the request leaves us to init.
  if (options.die_with_parent && (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent)) ::_exit(127);
  if (!options.working_directory.empty() && ::chdir(options.working_directory.c_str()) != 0) ::_exit(127);
  const auto redirect = [](int target, const char* path, int flags) {
    const int file = ::open(path, flags, 0644);
    if (file < 0 || ::dup2(file, target) < 0) ::_exit(127);
    ::close(file);
  };
  if (options.stdin_from_null) redirect(STDIN_FILENO, "/dev/null", O_RDONLY);
  const int output_flags = O_WRONLY | O_CREAT | (options.append_output ? O_APPEND : O_TRUNC);
  if (!options.stdout_path.empty()) redirect(STDOUT_FILENO, options.stdout_path.c_str(), output_flags);
  if (options.stderr_to_stdout) {
    if (::dup2(STDOUT_FILENO, STDERR_FILENO) < 0) ::_exit(127);
  } else if (!options.stderr_path.empty()) {
    redirect(STDERR_FILENO, options.stderr_path.c_str(), output_flags);
  }
  ::execve(arguments[0], arguments, environ);
  ::_exit(127);
}

}  // namespace

pid_t spawn_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  if (argv.empty()) throw std::invalid_argument("spawn_process: no program given");
  const std::string program = resolve_program(argv.front());
  std::vector<char*> arguments{const_cast<char*>(program.c_str())};
  for (std::size_t i = 1; i < argv.size(); ++i) arguments.push_back(const_cast<char*>(argv[i].c_str()));
  arguments.push_back(nullptr);
  // The child changes directory before it opens its streams and execs (exec_in_child), so every
  // path the caller gave relative to its own directory is made absolute here.
  ProcessOptions resolved = options;
  for (std::filesystem::path* stream : {&resolved.stdout_path, &resolved.stderr_path})
    if (!stream->empty()) *stream = std::filesystem::absolute(*stream);
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) throw std::runtime_error("cannot start " + program + ": " + std::strerror(errno));
  if (child == 0) exec_in_child(arguments.data(), resolved, parent);
  return child;
}

RunningProcess start_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  RunningProcess process;
  process.start = Clock::now();
  process.pid = spawn_process(argv, options);
  process.program = argv.front();
  process.time_limit_s = options.time_limit_s;
  return process;
}

std::optional<ProcessResult> poll_process(RunningProcess& process) {
  int status = 0;
  const pid_t done = waitpid(process.pid, &status, WNOHANG);
  if (done < 0 && errno != EINTR)
    throw std::runtime_error("waiting for " + process.program + ": " + std::strerror(errno));
  if (done != process.pid) {
    if (process.time_limit_s <= 0.0) return std::nullopt;
    const double elapsed = seconds_since(process.start);
    if (!process.terminated && elapsed > process.time_limit_s) {
      kill(process.pid, SIGTERM);  // shearbox stops after the step under way and writes its summary
      process.terminated = true;
    } else if (process.terminated && elapsed > process.time_limit_s + 10.0) {
      kill(process.pid, SIGKILL);
    }
    return std::nullopt;
  }
  ProcessResult result;
  result.timed_out = process.terminated;
  result.wall_time_s = seconds_since(process.start);
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
    // A child that cannot exec exits 127 (exec_in_child), as posix_spawnp's do.
    if (result.exit_code == 127 && process.program.find('/') == std::string::npos)
      throw std::runtime_error("cannot start " + process.program + " (exit 127: not found? see scripts/setup.sh)");
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  RunningProcess process = start_process(argv, options);
  while (true) {
    if (std::optional<ProcessResult> result = poll_process(process)) return *result;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::filesystem::path current_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

}  // namespace shearbox::report
