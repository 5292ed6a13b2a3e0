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

// Step counts that round to no step, overflow an int64, or an output interval longer than the
// run: `check` refuses them as `run` does, each naming its pointer, before any step.
TEST(CheckCommand, StepCountsThatVanishOrOverflowAreRefusedByCheckAndRun) {
  const TempDirectory directory("check_steps");
  const std::string tiny = testing_support::kTiny;
  const std::vector<std::pair<std::string, std::string>> cases{
      {" --set /protocol/shear_velocity=1e30", "/protocol/shear_displacement: lasts"},
      {" --set /numerics/dem/time_step_fraction=1e-300", "more than a run can count"},
      {" --set /output/interval=100", "/output/interval: 100 s is longer than the whole run"}};
  for (const auto& [set, message] : cases) {
    const CommandResult check = run_shearbox("check " + tiny + set, directory.path());
    EXPECT_EQ(check.exit_code, 2) << set << ": " << check.err;
    EXPECT_NE(check.err.find(message), std::string::npos) << set << ": " << check.err;
    const fs::path out = directory.path() / "out";
    const CommandResult run = run_shearbox("run " + tiny + set + " --out '" + out.string() + "'", directory.path());
    EXPECT_EQ(run.exit_code, 2) << set << ": " << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << set << ": " << run.err;
    EXPECT_FALSE(fs::exists(out / "series.csv")) << set;
  }
}

// /dev/zero as a scene reads without end: refused as not a regular file.
TEST(CheckCommand, ADeviceAsTheSceneIsRefused) {
  const TempDirectory directory("check_device");
  const CommandResult result = run_shearbox("check /dev/zero", directory.path());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("not a regular file"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace shearbox
