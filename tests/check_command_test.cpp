// `shearbox check`, run as a process: a bad scene exits 2 naming the pointer on stderr; the
// shipped scenes pass and print a resolved scene that reads back equal.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scene/scene_parser.h"

namespace shearbox {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string read_text(const fs::path& path) {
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

// Runs `shearbox ARGUMENTS` with stdout and stderr captured in files of `directory`.
CommandResult run_shearbox(const std::string& arguments, const fs::path& directory) {
  const fs::path out = directory / "stdout.txt";
  const fs::path err = directory / "stderr.txt";
  const std::string command = std::string("'") + SHEARBOX_EXECUTABLE + "' " + arguments + " >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

TEST(CheckCommand, BadSceneExitsTwoNamingThePointer) {
  const TempDirectory directory("check_bad");
  const fs::path scene = directory.path() / "bad.json";
  std::ofstream(scene) << R"({
    "materials": {"glass": {"density": 2500, "youngs_modulus": -5}},
    "protocol": {"type": "free", "duration": 1}
  })";
  const CommandResult result = run_shearbox("check '" + scene.string() + "'", directory.path());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/materials/glass/youngs_modulus: must be > 0 (got -5)"), std::string::npos)
      << result.err;
}

TEST(CheckCommand, OverrideIsAppliedBeforeValidation) {
  const TempDirectory directory("check_set");
  const CommandResult result =
      run_shearbox("check '" SHEARBOX_SOURCE_DIR "/scenes/tiny.json' --set /shear_box/gap=0.1", directory.path());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/shear_box/gap: must be smaller"), std::string::npos) << result.err;
}

TEST(CheckCommand, ShippedScenesPassAndPrintTheResolvedScene) {
  const TempDirectory directory("check_good");
  for (const char* name : {"table1", "quick", "tiny"}) {
    const std::string path = std::string(SHEARBOX_SOURCE_DIR "/scenes/") + name + ".json";
    const CommandResult result = run_shearbox("check '" + path + "'", directory.path());
    EXPECT_EQ(result.exit_code, 0) << name << ": " << result.err;
    EXPECT_EQ(scene::parse_scene(result.out), scene::load_scene(path)) << name;
  }
}

}  // namespace
}  // namespace shearbox
