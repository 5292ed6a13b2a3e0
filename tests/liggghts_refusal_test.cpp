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

struct Refusal {
  const char* name;
  std::string options;  // after `run tiny.json --backend liggghts --out DIR`; {dir} is the scratch folder
  const char* reason;   // in the message
};

class LiggghtsRefusal : public testing::TestWithParam<Refusal> {};

// Each is exit 2 with its reason, and no deck is written.
TEST_P(LiggghtsRefusal, IsExitTwoWithTheReasonBeforeTheDeck) {
  TempDirectory scratch(std::string("liggghts_refusal_") + GetParam().name);
  std::string options = GetParam().options;
  if (const auto at = options.find("{dir}"); at != std::string::npos) options.replace(at, 5, scratch.path().string());
  const CommandResult result = run_liggghts(options, scratch);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find(GetParam().reason), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "run" / "in.shearbox"));
}

INSTANTIATE_TEST_SUITE_P(
    Liggghts, LiggghtsRefusal,
    testing::Values(Refusal{"GrowthPacking", "",
                            "/protocol/packing: the liggghts backend needs \"pour\" (LIGGGHTS cannot grow"},
                    Refusal{"SaveState", kPour + " --save-state '{dir}/s.json'", "--save-state/--from-state"},
                    Refusal{"FromState", kPour + " --from-state " + kTiny, "--save-state/--from-state"},
                    Refusal{"Resume", kPour + " --resume", "cannot restart multisphere"},
                    Refusal{"Checkpoints", kPour + " --checkpoint-every 0.01", "--resume/--checkpoint-every"},
                    Refusal{"LinearContactLaw", kPour + " --set /numerics/dem/contact_law=linear",
                            "/numerics/dem/contact_law"}),
    [](const testing::TestParamInfo<Refusal>& refusal) { return std::string(refusal.param.name); });

// A LIGGGHTS that stops with an error (here a bad command-line argument through the launcher
// option): exit 3, LIGGGHTS's own ERROR line and the deck's path.
TEST(LiggghtsError, IsExitThreeWithItsMessageAndTheDeck) {
  TempDirectory scratch("liggghts_error");
  const CommandResult result = run_liggghts(kPour + " --mpirun 'liggghts -no-such-option'", scratch);
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("LIGGGHTS failed: ERROR"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("in.shearbox"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace shearbox
