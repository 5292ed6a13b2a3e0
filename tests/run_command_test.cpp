// `shearbox run` as a process: its files, its exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace shearbox {
namespace {

using testing_support::quoted;
using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

using testing_support::kTiny;

TEST(RunCommand, WritesSummaryAndSeriesAndRerunsIntoTheSameFolder) {
  const TempDirectory directory("run_tiny");
  const std::string out = quoted((directory.path() / "out").string());
  for (int attempt = 0; attempt < 2; ++attempt) {  // the second overwrites the finished first: --force
    const auto result = run_shearbox("run " + kTiny + " --out " + out + (attempt ? " --force" : ""), directory.path());
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  const auto summary = nlohmann::json::parse(read_text(directory.path() / "out" / "summary.json"));
  for (const char* key : {"backend", "steps", "time_step", "wall_time_s", "sphere_steps_per_s", "body_steps_per_s",
                          "max_overlap_ratio", "mu_b_mean", "mu_b_peak", "x_star_at_peak", "dilation_final",
                          "packing_fraction", "escaped_particles", "max_overlap_ratio_per_stage", "provenance"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["escaped_particles"], 0);
  // Force chains at the end of shear: a loaded packing has contacts, some of them above the mean.
  const auto& chains = summary.at("force_chains");
  EXPECT_GT(chains.at("contacts").get<int>(), 20);
  EXPECT_GT(chains.at("strong_fraction").get<double>(), 0.1);
  EXPECT_LT(chains.at("strong_fraction").get<double>(), 0.6);
  EXPECT_GT(chains.at("largest_force_ratio").get<double>(), 1.0);
  const std::string series = read_text(directory.path() / "out" / "series.csv");
  EXPECT_EQ(series.rfind("t,stage,shear_displacement,x_star,plate_z,z_star,F_N,F_S,mu_b,contacts,"
                         "max_overlap_ratio,kinetic_energy,",
                         0),
            0u);
  EXPECT_NE(series.find(",shear,"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(directory.path() / "out" / "summary.json.tmp"));
}

TEST(RunCommand, NumericalFailureExitsThreeNamingTheStep) {
  const TempDirectory directory("run_blowup");
  // Twenty times the stability limit, forced: the run must stop, not write NaN.
  const auto result = run_shearbox("run " + kTiny + " --out " + quoted((directory.path() / "out").string()) +
                                       " --set '/numerics/dem={\"time_step\": 1e-3, \"force_time_step\": true}'",
                                   directory.path());
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("numerical failure at step"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("body"), std::string::npos) << result.err;
}

TEST(RunCommand, PlateLeavingTheBoxExitsThreeAndKeepsTheSeries) {
  const TempDirectory directory("run_plate_escape");
  // Gravity upwards and no load: once loading frees the plate, it rises past the side walls'
  // top and a particle leaves the box (the E x 100 stress case on the quick scene did the same,
  // its plate pushed up by a stiff packing); the run stops before the particle meets a wall from
  // behind.
  const auto out = directory.path() / "out";
  const auto result = run_shearbox("run " + kTiny + " --out " + quoted(out.string()) +
                                       " --set '/gravity=[0, 0, 9.81]' --set /protocol/normal_load=0",
                                   directory.path());
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("(loading): 1 particle(s) left the box; the plate is at z = "), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("the side walls end at 0.01825 m"), std::string::npos) << result.err;
  EXPECT_NE(read_text(out / "series.csv").find(",loading,"), std::string::npos) << "what was written is kept";
}

TEST(RunCommand, StepAboveTheLimitIsBadInput) {
  const TempDirectory directory("run_step");
  const auto result =
      run_shearbox("run " + kTiny + " --out " + quoted((directory.path() / "out").string()) +
                       " --set '/numerics/dem={\"time_step\": 1e-3}'",
                   directory.path());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/numerics/dem/time_step: 0.001 s is above the stability limit"), std::string::npos)
      << result.err;
}

TEST(RunCommand, UnknownTemplateIsBadInput) {
  const TempDirectory directory("run_bad");
  const auto result = run_shearbox(
      "run " + kTiny + " --out " + quoted((directory.path() / "out").string()) + " --set /particles/template=nothing",
      directory.path());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/particles/template"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace shearbox
