// Running the `shearbox` executable from tests: a scratch directory and a captured command.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace shearbox::testing_support {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// 'text', for a shell command line (built by appending: g++ 12 warns, -Wrestrict, on "'" + s).
inline std::string quoted(const std::string& text) {
  std::string result(1, '\'');
  result += text;
  result += '\'';
  return result;
}

// The tiny test scene as a quoted command-line argument, and the overrides that cut its shear to
// half a millimetre (a run of about a second).
inline const std::string kTiny = quoted(SHEARBOX_SOURCE_DIR "/scenes/tiny.json");
inline const std::string kShort =
    " --set /protocol/shear_displacement=0.0005 --set '/protocol/average_window=[0.0001,0.0004]'";

inline std::string read_text(const fs::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// A fresh directory for one test's files, removed at the end.
class TempDirectory {
 public:
  explicit TempDirectory(const std::string& name)
      : path_(fs::temp_directory_path() / ("shearbox_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDirectory() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Runs `EXECUTABLE ARGUMENTS` with stdout and stderr captured in files of `directory`.
inline CommandResult run_executable(const std::string& executable, const std::string& arguments,
                                    const fs::path& directory) {
  const fs::path out = directory / "stdout.txt";
  const fs::path err = directory / "stderr.txt";
  const std::string command = quoted(executable) + " " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

// Runs the built `shearbox`.
inline CommandResult run_shearbox(const std::string& arguments, const fs::path& directory) {
  return run_executable(SHEARBOX_EXECUTABLE, arguments, directory);
}

}  // namespace shearbox::testing_support
