// `shearbox run --backend liggghts`: what LIGGGHTS cannot do is refused with exit 2 and the
// reason, before anything is written; a LIGGGHTS failure is exit 3 with its message and the deck.
#include <gtest/gtest.h>

#include "cli_test_support.h"

namespace shearbox {
namespace {

using testing_support::CommandResult;
using testing_support::kTiny;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

const std::string kPour = " --set /protocol/packing=pour";

CommandResult run_liggghts(const std::string& options, const TempDirectory& scratch) {
  return run_shearbox("run " + kTiny + " --backend liggghts --out '" + (scratch.path() / "run").string() + "'" + options,
                      scratch.path());
}

TEST(LiggghtsRefusal, GrowthPackingIsRefusedNamingThePointer) {
  TempDirectory scratch("liggghts_growth");
  const CommandResult result = run_liggghts("", scratch);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/protocol/packing"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("cannot grow"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "run" / "in.shearbox"));
}

TEST(LiggghtsRefusal, StateFilesAreRefused) {
  TempDirectory scratch("liggghts_state");
  const CommandResult save = run_liggghts(kPour + " --save-state '" + (scratch.path() / "s.json").string() + "'", scratch);
  EXPECT_EQ(save.exit_code, 2);
  EXPECT_NE(save.err.find("--save-state/--from-state"), std::string::npos) << save.err;
  const CommandResult from = run_liggghts(kPour + " --from-state " + kTiny, scratch);
  EXPECT_EQ(from.exit_code, 2);
  EXPECT_NE(from.err.find("--save-state/--from-state"), std::string::npos) << from.err;
}

TEST(LiggghtsRefusal, ResumeAndCheckpointsAreRefused) {
  TempDirectory scratch("liggghts_resume");
  const CommandResult resume = run_liggghts(kPour + " --resume", scratch);
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_NE(resume.err.find("cannot restart multisphere"), std::string::npos) << resume.err;
  const CommandResult checkpoints = run_liggghts(kPour + " --checkpoint-every 0.01", scratch);
  EXPECT_EQ(checkpoints.exit_code, 2);
  EXPECT_NE(checkpoints.err.find("--resume/--checkpoint-every"), std::string::npos) << checkpoints.err;
}

TEST(LiggghtsRefusal, TheLinearContactLawIsRefused) {
  TempDirectory scratch("liggghts_linear");
  const CommandResult result = run_liggghts(kPour + " --set /numerics/dem/contact_law=linear", scratch);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/numerics/dem/contact_law"), std::string::npos) << result.err;
}

// A LIGGGHTS that stops with an error (here a bad command-line argument through the launcher
// option): exit 3, LIGGGHTS's own ERROR line and the deck's path.
TEST(LiggghtsRefusal, ALiggghtsErrorIsExitThreeWithItsMessageAndTheDeck) {
  TempDirectory scratch("liggghts_error");
  const CommandResult result = run_liggghts(kPour + " --mpirun 'liggghts -no-such-option'", scratch);
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("LIGGGHTS failed: ERROR"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("in.shearbox"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace shearbox
