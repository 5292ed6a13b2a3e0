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

#include "cli_test_support.h"
#include "scene/scene_parser.h"

namespace shearbox {
namespace {

using testing_support::CommandResult;
using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;
namespace fs = std::filesystem;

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
