// The direct-shear protocol on the DEM engine: the three stages on the tiny scene, the force
// balance, determinism across threads, save-state / from-state, and the similarity scale.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "dem/dem_engine.h"
#include "protocol/direct_shear_setup.h"
#include "scene/scene_parser.h"
#include "tiny_scene_figures.h"

namespace shearbox {
namespace {

// Keeps the series in memory.
class SeriesRecorder final : public protocol::RunObserver {
 public:
  void record(const protocol::Engine&) override {}
  void progress(const std::string&, double, const protocol::Engine&) override {}
  void series(const protocol::ShearSeriesRecord& record) override { records.push_back(record); }
  std::vector<protocol::ShearSeriesRecord> records;
};

struct ShearRun {
  protocol::DirectShearResult result;
  std::vector<protocol::ShearSeriesRecord> records;
  std::string state_text;  // the packing after loading, as a state file holds it
};

ShearRun run_scene(const scene::SceneSpec& scene, int threads, const scene::PackingState* state = nullptr) {
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, state);
  scene::DemNumerics numerics = scene.numerics.dem;
  numerics.threads = threads;
  dem::DemEngine engine(world.built, numerics);
  protocol::DirectShearOptions options = protocol::prepare_engine(engine, world, scene);
  ShearRun run;
  options.after_loading = [&](const protocol::Engine& loaded, double plate_velocity) {
    run.state_text = scene::print_packing_state(protocol::packing_state(loaded, world, scene, plate_velocity));
  };
  SeriesRecorder recorder;
  run.result = protocol::run_direct_shear(engine, world.built, world.walls, scene, options, recorder);
  run.records = recorder.records;
  return run;
}

scene::SceneSpec tiny(const std::vector<scene::Override>& overrides = {}) {
  return scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/tiny.json", overrides);
}

std::vector<protocol::ShearSeriesRecord> shear_rows(const std::vector<protocol::ShearSeriesRecord>& records) {
  std::vector<protocol::ShearSeriesRecord> rows;
  for (const auto& r : records)
    if (std::string(r.stage) == "shear") rows.push_back(r);
  return rows;
}

// Every field of two series, bit for bit.
void expect_same_series(const std::vector<protocol::ShearSeriesRecord>& a,
                        const std::vector<protocol::ShearSeriesRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].time, b[i].time) << "row " << i;
    EXPECT_EQ(a[i].shear_force, b[i].shear_force) << "row " << i;
    EXPECT_EQ(a[i].normal_force, b[i].normal_force) << "row " << i;
    EXPECT_EQ(a[i].plate_z, b[i].plate_z) << "row " << i;
    EXPECT_EQ(a[i].contacts, b[i].contacts) << "row " << i;
    EXPECT_EQ(a[i].kinetic_energy, b[i].kinetic_energy) << "row " << i;
    EXPECT_EQ(a[i].shear_force_parts, b[i].shear_force_parts) << "row " << i;
  }
}

TEST(DirectShear, TinySceneRunsTheThreeStages) {
  const ShearRun run = run_scene(tiny(), 1);
  const auto& r = run.result;
  for (const auto& stage : r.stages) EXPECT_GT(stage.steps, 0);
  EXPECT_TRUE(r.loading_converged);
  EXPECT_EQ(r.escaped_particles, 0);
  // The sample resists the shear (mu_b > 0), and one packing lies within three packing spreads
  // of the scene's mean (tiny_scene_figures.h).
  EXPECT_GT(r.mu_b_mean, 0.0);
  EXPECT_LT(r.mu_b_mean, testing::kTinyMuBMean + 3.0 * testing::kTinyMuBSpread);
  EXPECT_GE(r.mu_b_peak, r.mu_b_mean);
  EXPECT_GT(r.packing_fraction, 0.35);
  EXPECT_LT(r.packing_fraction, 0.70);
  EXPECT_GT(r.coordination_number, 2.0);
  std::printf("tiny: mu_b_mean %.4f peak %.4f at x* %.3f, dilation %.4f, packing %.4f, coordination %.2f\n",
              r.mu_b_mean, r.mu_b_peak, r.x_star_at_peak, r.dilation_final, r.packing_fraction,
              r.coordination_number);
}

TEST(DirectShear, ForcesBalance) {
  const ShearRun run = run_scene(tiny(), 1);
  // Over the averaging window the sample barely accelerates: the x-force on the upper box equals
  // minus that on the lower box, and the plate carries the load and its own weight. Measured:
  // 2e-5 and 5e-7; the bounds leave room for other packings.
  EXPECT_LT(run.result.shear_balance_error, 1e-3);
  EXPECT_LT(run.result.plate_force_error, 1e-3);
  // Every record: F_N = P + W_P + W_M with W_M at most the weight of all particles.
  const auto scene = tiny();
  for (const auto& row : shear_rows(run.records)) {
    EXPECT_GE(row.normal_force, scene.protocol.normal_load);
    EXPECT_NEAR(row.mu_b, row.shear_force / row.normal_force, 1e-15);
  }
}

TEST(DirectShear, SameSeriesForOneAndTwoThreads) {
  // 280 clumps (560 spheres) in Table 1's box, so the engine's loops really run on two threads
  // (it uses one below 512 spheres); short stages.
  const auto scene = scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/table1.json",
                                       {{"/particles/count", "280"},
                                        {"/protocol/growth/duration", "0.01"},
                                        {"/protocol/growth/settle_time", "0.005"},
                                        {"/protocol/loading/min_duration", "0.01"},
                                        {"/protocol/loading/ramp_duration", "0.005"},
                                        {"/protocol/loading/max_duration", "0.02"},
                                        {"/protocol/shear_displacement", "0.0002"},
                                        {"/protocol/average_window", "[0.0001, 0.0002]"}});
  const ShearRun one = run_scene(scene, 1);
  const ShearRun two = run_scene(scene, 2);
  expect_same_series(one.records, two.records);
  EXPECT_EQ(one.result.mu_b_mean, two.result.mu_b_mean);
}

TEST(DirectShear, FromStateShearsAsOneRun) {
  const auto scene = tiny();
  const ShearRun whole = run_scene(scene, 1);
  ASSERT_FALSE(whole.state_text.empty());
  const scene::PackingState state = scene::parse_packing_state(whole.state_text);  // through text, as a file
  const ShearRun resumed = run_scene(scene, 1, &state);
  expect_same_series(shear_rows(whole.records), shear_rows(resumed.records));
  EXPECT_EQ(whole.result.mu_b_mean, resumed.result.mu_b_mean);
  EXPECT_EQ(whole.result.mu_b_peak, resumed.result.mu_b_peak);
  EXPECT_EQ(whole.result.dilation_final, resumed.result.dilation_final);
}

TEST(DirectShear, AlphaFourGivesTheSameDimensionlessSummary) {
  const ShearRun base = run_scene(tiny(), 1);
  const ShearRun scaled = run_scene(tiny({{"/scale/alpha", "4"}}), 1);
  auto expect_close = [](double a, double b, const char* what) {
    EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(a))) << what;
    std::printf("%-18s alpha 1: %.17g  alpha 4: %.17g  %s\n", what, a, b, a == b ? "(bit-identical)" : "");
  };
  expect_close(base.result.mu_b_mean, scaled.result.mu_b_mean, "mu_b_mean");
  expect_close(base.result.mu_b_peak, scaled.result.mu_b_peak, "mu_b_peak");
  expect_close(base.result.x_star_at_peak, scaled.result.x_star_at_peak, "x_star_at_peak");
  expect_close(base.result.dilation_final, scaled.result.dilation_final, "dilation_final");
  expect_close(base.result.packing_fraction, scaled.result.packing_fraction, "packing_fraction");
  EXPECT_EQ(base.result.stages[2].steps, scaled.result.stages[2].steps);  // steps do not depend on alpha
}

// The normal controls of the shear stage (normal_control.h) on the tiny scene.
scene::SceneSpec tiny_control(const std::string& control, const std::string& stiffness = "") {
  std::vector<scene::Override> overrides{{"/protocol/normal_control", control}};
  if (!stiffness.empty()) overrides.push_back({"/protocol/normal_stiffness", stiffness});
  return tiny(overrides);
}

struct NormalForceRange {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double mean = 0.0;
  double max_plate_travel = 0.0;  // m, max |z - z0|
};

NormalForceRange shear_normal_force(const ShearRun& run) {
  NormalForceRange range;
  const auto rows = shear_rows(run.records);
  for (const auto& r : rows) {
    range.min = std::min(range.min, r.normal_force);
    range.max = std::max(range.max, r.normal_force);
    range.mean += r.normal_force / static_cast<double>(rows.size());
    range.max_plate_travel = std::max(range.max_plate_travel, std::abs(r.plate_z - run.result.plate_z_after_loading));
  }
  return range;
}

TEST(NormalControl, ConstantVolumeHoldsThePlateAndMeasuresAVaryingNormalForce) {
  const auto scene = tiny_control("constant_volume");
  const ShearRun run = run_scene(scene, 1);
  const auto rows = shear_rows(run.records);
  ASSERT_GT(rows.size(), 100u);
  const double z0 = run.result.plate_z_after_loading;
  double particle_weight = 0.0;
  for (const auto& body : protocol::build_direct_shear_world(scene, nullptr).built.bodies)
    particle_weight += body.mass * 9.81;
  for (const auto& r : rows) {
    ASSERT_NEAR(r.plate_z, z0, 1e-9) << "t = " << r.time;
    // F_N is the plate's measured force plus W_M, the weight of the particles above the shear plane.
    ASSERT_GE(r.normal_force - r.plate_force_z, 0.0) << "t = " << r.time;
    ASSERT_LE(r.normal_force - r.plate_force_z, particle_weight) << "t = " << r.time;
  }
  const NormalForceRange range = shear_normal_force(run);
  const double load = scene.protocol.normal_load;
  std::printf("CV: F_N %.3f .. %.3f N (P = %.3f N), mean %.3f\n", range.min, range.max, load, range.mean);
  // Held at its height, the sample presses the plate as it tends to dilate or contract: F_N ranges
  // over more than 5 % of P (a constant load keeps F_N within the change of W_M of P + W_P).
  EXPECT_GT(range.max - range.min, 0.05 * load);
}

TEST(NormalControl, ZeroStiffnessIsConstantLoadBitForBit) {
  const ShearRun load = run_scene(tiny_control("constant_load"), 1);
  const ShearRun spring = run_scene(tiny_control("constant_stiffness", "0"), 1);
  expect_same_series(load.records, spring.records);
  EXPECT_EQ(load.result.mu_b_mean, spring.result.mu_b_mean);
  EXPECT_EQ(load.result.dilation_final, spring.result.dilation_final);
}

TEST(NormalControl, LargeStiffnessTendsToConstantVolume) {
  const double load = tiny().protocol.normal_load;
  const NormalForceRange cv = shear_normal_force(run_scene(tiny_control("constant_volume"), 1));
  const NormalForceRange cnl = shear_normal_force(run_scene(tiny_control("constant_load"), 1));
  const NormalForceRange stiff = shear_normal_force(run_scene(tiny_control("constant_stiffness", "1e7"), 1));
  const NormalForceRange stiffer = shear_normal_force(run_scene(tiny_control("constant_stiffness", "1e9"), 1));
  std::printf("F_N min / mean / max (N): CV %.3f / %.3f / %.3f, k 1e9 %.3f / %.3f / %.3f, CNL %.3f / %.3f / %.3f; "
              "plate travel (m): CNL %.3g, k 1e7 %.3g, k 1e9 %.3g\n",
              cv.min, cv.mean, cv.max, stiffer.min, stiffer.mean, stiffer.max, cnl.min, cnl.mean, cnl.max,
              cnl.max_plate_travel,
              stiff.max_plate_travel, stiffer.max_plate_travel);
  // The spring carries the departure of the particles' force from the load, at most about CV's
  // range of F_N: the plate's travel is that over k, and falls as 1/k.
  const double force_range = cv.max - cv.min;
  EXPECT_LT(stiff.max_plate_travel, 2.0 * force_range / 1e7);
  EXPECT_LT(stiffer.max_plate_travel, 2.0 * force_range / 1e9);
  EXPECT_GT(stiff.max_plate_travel / stiffer.max_plate_travel, 30.0);
  EXPECT_LT(stiffer.max_plate_travel, 1e-3 * cnl.max_plate_travel);
  // With the plate all but held, F_N follows CV's (a different realisation after the first nm of
  // travel, so within a few % of P rather than bit for bit).
  EXPECT_NEAR(stiffer.mean, cv.mean, 0.02 * load);
  EXPECT_NEAR(stiffer.min, cv.min, 0.03 * load);
  EXPECT_NEAR(stiffer.max, cv.max, 0.03 * load);
}

}  // namespace
}  // namespace shearbox
