#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "report/subprocess.h"

namespace shearbox {
namespace {

namespace fs = std::filesystem;

// A child that runs in another directory still writes its streams where the caller's relative
// paths point (the LIGGGHTS backend runs in the run folder and logs into it: with a relative
// --out, its log once resolved against the run folder a second time and the launch exited 127).
TEST(Subprocess, RelativeStreamPathsAreTheCallersWhenTheChildChangesDirectory) {
  const fs::path folder = fs::temp_directory_path() / "shearbox_subprocess_test";
  fs::remove_all(folder);
  fs::create_directories(folder / "work");
  report::ProcessOptions options;
  options.working_directory = folder / "work";
  options.stdout_path = fs::relative(folder / "out.txt", fs::current_path());
  ASSERT_TRUE(options.stdout_path.is_relative());
  const report::ProcessResult result = report::run_process({"sh", "-c", "pwd"}, options);
  ASSERT_EQ(result.exit_code, 0);
  std::ifstream written(folder / "out.txt");
  std::stringstream text;
  text << written.rdbuf();
  EXPECT_EQ(fs::path(text.str().substr(0, text.str().find('\n'))), fs::canonical(folder / "work"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace shearbox
