#include "liggghts/liggghts_process.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "report/subprocess.h"

namespace shearbox::liggghts {
namespace {

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::vector<std::string> command_line(const LaunchOptions& launch, const std::filesystem::path& deck) {
  std::vector<std::string> argv;
  if (!launch.mpirun.empty()) {
    argv = split_words(launch.mpirun);
  } else if (launch.ranks > 1) {
    argv = {"mpirun", "-np", std::to_string(launch.ranks)};
    if (geteuid() == 0) argv.push_back("--allow-run-as-root");
  }
  // Line-buffered screen output: LIGGGHTS's error line reaches the log before MPI_Abort.
  for (const std::string& word : {std::string("stdbuf"), std::string("-oL"), launch.executable, std::string("-echo"), std::string("none"),
                                  std::string("-log"), std::string("none"), std::string("-in"),
                                  deck.filename().string()})
    argv.push_back(word);
  return argv;
}

// Follows the log as LIGGGHTS writes it: stage markers and errors.
class LogFollower {
 public:
  explicit LogFollower(const std::filesystem::path& log) : log_(log) {}

  // Reads what was added since the last call; prints stage changes, and the time on a terminal.
  void poll() {
    std::ifstream in(log_);
    if (!in) return;
    in.seekg(offset_);
    std::string line;
    while (std::getline(in, line)) {
      if (in.eof()) break;  // a partial line: read it again next time
      offset_ = in.tellg();
      if (line.rfind("shearbox-stage ", 0) == 0) {
        std::fprintf(stderr, "liggghts: %s\n", line.substr(15).c_str());
      } else if (line.find("ERROR") != std::string::npos && error_.empty()) {
        error_ = line;
      } else if (isatty(STDERR_FILENO)) {
        const std::vector<std::string> words = split_words(line);
        if (words.size() == 5 && std::isdigit(static_cast<unsigned char>(words[0][0])))
          std::fprintf(stderr, "\rliggghts: step %s, t = %s s   ", words[0].c_str(), words[1].c_str());
      }
    }
  }
  const std::string& error() const { return error_; }

 private:
  std::filesystem::path log_;
  std::streamoff offset_ = 0;
  std::string error_;
};

}  // namespace

double run_liggghts(const LaunchOptions& launch, const std::filesystem::path& deck, const std::filesystem::path& log) {
  report::ProcessOptions options;
  options.working_directory = deck.parent_path();
  options.stdout_path = log;
  options.stderr_to_stdout = true;
  options.stdin_from_null = true;
  const std::vector<std::string> argv = command_line(launch, deck);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = -1;
  try {
    pid = report::spawn_process(argv, options);
  } catch (const std::runtime_error& error) {
    throw LiggghtsFailure(fmt::format("LIGGGHTS could not be started ({}); deck {}", error.what(), deck.string()));
  }
  LogFollower follower(log);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    follower.poll();
    if (done == pid) break;
    if (done < 0) throw LiggghtsFailure("waiting for LIGGGHTS failed; deck " + deck.string());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  follower.poll();
  const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool exited = WIFEXITED(status);
  const int code = exited ? WEXITSTATUS(status) : -1;
  if (!follower.error().empty() || !exited || code != 0) {
    std::string what = follower.error();
    if (what.empty())
      what = exited ? fmt::format("exit status {}", code) : fmt::format("killed by signal {}", WTERMSIG(status));
    throw LiggghtsFailure(fmt::format("LIGGGHTS failed: {} (deck {}, log {})", what, deck.string(), log.string()));
  }
  return wall_time;
}

}  // namespace shearbox::liggghts
