// Provenance: `--version` and every summary name the commit the binary was built from, taken at
// build time (cmake/write_git_commit.cmake), so a commit made after configuring is not misnamed.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cli_test_support.h"
#include "report/build_provenance.h"

namespace shearbox {
namespace {

// The source tree's commit now, as git names it (12 hex digits).
std::string source_commit(const testing_support::TempDirectory& directory) {
  const auto result = testing_support::run_executable(
      "git", "-C " + testing_support::quoted(SHEARBOX_SOURCE_DIR) + " rev-parse --short=12 HEAD", directory.path());
  std::string commit = result.out;
  while (!commit.empty() && (commit.back() == '\n' || commit.back() == '\r')) commit.pop_back();
  return commit;
}

TEST(Provenance, TheBuildNamesTheCommitOfItsSources) {
  const testing_support::TempDirectory directory("provenance");
  const std::string commit = source_commit(directory);
  ASSERT_EQ(commit.size(), 12u) << "git rev-parse gave '" << commit << "'";
  const std::string built = report::build_git_commit();
  // "-dirty" when the sources differed from the commit at build time.
  EXPECT_TRUE(built == commit || built == commit + "-dirty") << built << " against " << commit;
  const auto version = testing_support::run_shearbox("--version", directory.path());
  ASSERT_EQ(version.exit_code, 0) << version.err;
  EXPECT_NE(version.out.find("(" + built + ")"), std::string::npos) << version.out;
}

}  // namespace
}  // namespace shearbox
