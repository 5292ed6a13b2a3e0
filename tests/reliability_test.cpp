// Reliability (issue 8): checkpoints that continue a run bit for bit, the rules of the --out
// folder, runs killed or terminated and resumed, refusal of particle counts that cannot fit in
// memory, and the parser against the committed fuzz corpus.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "cli_test_support.h"
#include "dem/dem_engine.h"
#include "protocol/direct_shear_setup.h"
#include "protocol/free_protocol.h"
#include "protocol/particle_memory.h"
#include "report/run_checkpoint.h"
#include "scene/scene_error.h"
#include "scene/scene_parser.h"

extern char** environ;

namespace shearbox {
namespace {

namespace fs = std::filesystem;
using testing_support::quoted;
using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

// ---- Checkpoints in the protocol -----------------------------------------------------------

// Keeps the series; asks to stop after `stop_after_steps` steps (0: never), as an interrupt does.
class Recorder final : public protocol::RunObserver {
 public:
  explicit Recorder(std::int64_t stop_after_steps = 0) : stop_after_steps_(stop_after_steps) {}
  bool stop_requested() const override { return stop_after_steps_ > 0 && ++steps_ >= stop_after_steps_; }
  void record(const protocol::Engine&) override {}
  void progress(const std::string&, double, const protocol::Engine&) override {}
  void series(const protocol::ShearSeriesRecord& record) override { records.push_back(record); }
  std::vector<protocol::ShearSeriesRecord> records;

 private:
  std::int64_t stop_after_steps_;
  mutable std::int64_t steps_ = 0;
};

// A checkpoint as the file holds it, with the number of series rows written before it.
struct SavedCheckpoint {
  std::string text;
  std::size_t rows = 0;
};

struct TinyRun {
  protocol::DirectShearResult result;
  std::vector<protocol::ShearSeriesRecord> records;
  std::vector<SavedCheckpoint> checkpoints;
};

// The tiny scene with a shorter shear, so that a test runs it several times in a few seconds.
scene::SceneSpec short_tiny() {
  return scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/tiny.json",
                           {{"/protocol/shear_displacement", "0.001"}, {"/protocol/average_window", "[2e-4, 8e-4]"}});
}

// One run on the DEM engine (1 thread): from the start, or continued from `resume` (file text).
TinyRun run_tiny(const scene::SceneSpec& scene, double checkpoint_every, std::int64_t stop_after_steps,
             const std::string* resume = nullptr) {
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
  scene::DemNumerics numerics = scene.numerics.dem;
  numerics.threads = 1;
  dem::DemEngine engine(world.built, numerics);
  protocol::DirectShearOptions options = protocol::prepare_engine(engine, world, scene);
  TinyRun run;
  Recorder recorder(stop_after_steps);
  options.checkpoint_every = checkpoint_every;
  options.write_checkpoint = [&](const protocol::DirectShearCheckpoint& shear) {
    const report::RunCheckpoint checkpoint{scene::scene_hash(scene), "dem", false, {}, shear};
    run.checkpoints.push_back({report::print_run_checkpoint(checkpoint), recorder.records.size()});
  };
  std::optional<report::RunCheckpoint> loaded;
  if (resume) {
    loaded = report::parse_run_checkpoint(*resume);  // through text, as from the file
    options.resume = &loaded->shear;
  }
  run.result = protocol::run_direct_shear(engine, world.built, world.walls, scene, options, recorder);
  run.records = recorder.records;
  return run;
}

// Every field of the rows of `whole` from `first` on against `tail`, bit for bit.
void expect_same_rows(const std::vector<protocol::ShearSeriesRecord>& whole, std::size_t first,
                      const std::vector<protocol::ShearSeriesRecord>& tail) {
  ASSERT_EQ(whole.size(), first + tail.size());
  for (std::size_t i = 0; i < tail.size(); ++i) {
    const auto& a = whole[first + i];
    const auto& b = tail[i];
    EXPECT_EQ(a.time, b.time) << "row " << first + i;
    EXPECT_STREQ(a.stage, b.stage) << "row " << first + i;
    EXPECT_EQ(a.shear_displacement, b.shear_displacement) << "row " << first + i;
    EXPECT_EQ(a.plate_z, b.plate_z) << "row " << first + i;
    EXPECT_EQ(a.normal_force, b.normal_force) << "row " << first + i;
    EXPECT_EQ(a.shear_force, b.shear_force) << "row " << first + i;
    EXPECT_EQ(a.shear_force_parts, b.shear_force_parts) << "row " << first + i;
    EXPECT_EQ(a.contacts, b.contacts) << "row " << first + i;
    EXPECT_EQ(a.max_overlap_ratio, b.max_overlap_ratio) << "row " << first + i;
    EXPECT_EQ(a.kinetic_energy, b.kinetic_energy) << "row " << first + i;
    EXPECT_EQ(a.plate_force_z, b.plate_force_z) << "row " << first + i;
    EXPECT_EQ(a.lower_box_force_x, b.lower_box_force_x) << "row " << first + i;
  }
}

// Every figure of the result but the wall times, bit for bit.
void expect_same_result(const protocol::DirectShearResult& a, const protocol::DirectShearResult& b) {
  EXPECT_FALSE(b.interrupted);
  for (std::size_t s = 0; s < a.stages.size(); ++s) {
    EXPECT_EQ(a.stages[s].steps, b.stages[s].steps) << "stage " << s;
    EXPECT_EQ(a.stages[s].end_time, b.stages[s].end_time) << "stage " << s;
    EXPECT_EQ(a.stages[s].max_overlap_ratio, b.stages[s].max_overlap_ratio) << "stage " << s;
    EXPECT_EQ(a.stages[s].overlap_ratio_p99, b.stages[s].overlap_ratio_p99) << "stage " << s;
  }
  EXPECT_EQ(a.loading_converged, b.loading_converged);
  EXPECT_EQ(a.plate_z_after_loading, b.plate_z_after_loading);
  EXPECT_EQ(a.packing_fraction, b.packing_fraction);
  EXPECT_EQ(a.coordination_number, b.coordination_number);
  EXPECT_EQ(a.mu_b_mean, b.mu_b_mean);
  EXPECT_EQ(a.mu_b_peak, b.mu_b_peak);
  EXPECT_EQ(a.x_star_at_peak, b.x_star_at_peak);
  EXPECT_EQ(a.dilation_final, b.dilation_final);
  EXPECT_EQ(a.escaped_particles, b.escaped_particles);
  EXPECT_EQ(a.plate_force_error, b.plate_force_error);
  EXPECT_EQ(a.shear_balance_error, b.shear_balance_error);
}

std::string stage_of(const std::string& checkpoint_text) {
  return nlohmann::json::parse(checkpoint_text)["progress"]["stage"];
}

// Periodic checkpoints fall on records; resuming from the first of each stage gives the rest of
// the uninterrupted run.
TEST(Checkpoint, ResumingFromACheckpointOfEachStageGivesTheUninterruptedRun) {
  const scene::SceneSpec scene = short_tiny();
  const TinyRun whole = run_tiny(scene, 0.02, 0);
  ASSERT_FALSE(whole.result.interrupted);
  std::vector<const SavedCheckpoint*> firsts;  // the first checkpoint of each stage
  std::string last_stage;
  for (const auto& checkpoint : whole.checkpoints)
    if (const std::string stage = stage_of(checkpoint.text); stage != last_stage) {
      firsts.push_back(&checkpoint);
      last_stage = stage;
    }
  ASSERT_EQ(firsts.size(), 3u) << "want a checkpoint in growth, loading and shear";
  for (const SavedCheckpoint* checkpoint : firsts) {
    SCOPED_TRACE(stage_of(checkpoint->text));
    const TinyRun resumed = run_tiny(scene, 0.02, 0, &checkpoint->text);
    expect_same_rows(whole.records, checkpoint->rows, resumed.records);
    expect_same_result(whole.result, resumed.result);
  }
}

// The normal controls continue exactly too: from a checkpoint in shear under constant volume and
// under constant stiffness, with the lab figures, which come from the shear path and the fabric
// the checkpoint carries.
TEST(Checkpoint, ConstantVolumeAndStiffnessResumeMidShearExactly) {
  const std::vector<std::vector<scene::Override>> controls{
      {{"/protocol/normal_control", "constant_volume"}},
      {{"/protocol/normal_control", "constant_stiffness"}, {"/protocol/normal_stiffness", "1e5"}}};
  for (const auto& control : controls) {
    SCOPED_TRACE(control[0].value);
    std::vector<scene::Override> overrides{{"/protocol/shear_displacement", "0.001"},
                                           {"/protocol/average_window", "[2e-4, 8e-4]"}};
    overrides.insert(overrides.end(), control.begin(), control.end());
    const scene::SceneSpec scene = scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/tiny.json", overrides);
    const TinyRun whole = run_tiny(scene, 0.02, 0);
    ASSERT_FALSE(whole.checkpoints.empty());
    const SavedCheckpoint& last = whole.checkpoints.back();
    ASSERT_EQ(stage_of(last.text), "shear");
    const TinyRun resumed = run_tiny(scene, 0.02, 0, &last.text);
    expect_same_rows(whole.records, last.rows, resumed.records);
    expect_same_result(whole.result, resumed.result);
    EXPECT_EQ(whole.result.lab.tau_peak, resumed.result.lab.tau_peak);
    EXPECT_EQ(whole.result.lab.sigma_residual, resumed.result.lab.sigma_residual);
    EXPECT_EQ(whole.result.lab.psi_max_deg, resumed.result.lab.psi_max_deg);
    EXPECT_EQ(whole.result.shear_path.size(), resumed.result.shear_path.size());
    EXPECT_EQ(whole.result.fabric_after_loading.tensor, resumed.result.fabric_after_loading.tensor);
    EXPECT_EQ(whole.result.fabric_at_peak.tensor, resumed.result.fabric_at_peak.tensor);
    EXPECT_EQ(whole.result.fabric_final.tensor, resumed.result.fabric_final.tensor);
    EXPECT_EQ(whole.result.kinetic_energy_after_loading, resumed.result.kinetic_energy_after_loading);
  }
}

// An interrupt stops the run between any two steps, mid-interval or just before a record is
// taken; the checkpoint it writes continues the run exactly. Step counts from the whole run.
TEST(Checkpoint, InterruptCheckpointsMidLoadingAndMidShearContinueExactly) {
  const scene::SceneSpec scene = short_tiny();
  const TinyRun whole = run_tiny(scene, 0.0, 0);
  const std::int64_t growth = whole.result.stages[0].steps;
  const std::int64_t loading = whole.result.stages[1].steps;
  const std::int64_t shear = whole.result.stages[2].steps;
  const std::int64_t interval =
      protocol::steps_between_records(scene.output.interval, whole.result.stages[0].end_time / static_cast<double>(growth));
  for (const std::int64_t stop : {growth + 3 * interval,              // loading, a record due
                                  growth + loading + shear / 2 + 7}) {  // shear, mid-interval
    SCOPED_TRACE(stop);
    const TinyRun stopped = run_tiny(scene, 0.0, stop);
    ASSERT_TRUE(stopped.result.interrupted);
    ASSERT_EQ(stopped.checkpoints.size(), 1u);
    const TinyRun resumed = run_tiny(scene, 0.0, 0, &stopped.checkpoints[0].text);
    expect_same_rows(whole.records, stopped.records.size(), resumed.records);
    expect_same_result(whole.result, resumed.result);
  }
}

TEST(Checkpoint, ACorruptCheckpointNamesTheField) {
  const scene::SceneSpec scene = short_tiny();
  const TinyRun stopped = run_tiny(scene, 0.0, 50);
  ASSERT_EQ(stopped.checkpoints.size(), 1u);
  nlohmann::json json = nlohmann::json::parse(stopped.checkpoints[0].text);
  json["progress"]["stage"] = "sifting";
  json["progress"]["record_interval"].erase("shear_force");
  try {
    report::parse_run_checkpoint(json.dump());
    FAIL() << "a corrupt checkpoint was read";
  } catch (const scene::SceneError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("/progress/stage"), std::string::npos) << what;
    EXPECT_NE(what.find("/progress/record_interval/shear_force"), std::string::npos) << what;
  }
}

// ---- The command: folder rules, kill, terminate, resume --------------------------------------

using testing_support::kTiny;
// The tiny scene cut to a tenth of a second of simulated time: for the folder rules.
const std::string kBrief =
    " --set /protocol/growth/duration=0.01 --set /protocol/growth/settle_time=0.005"
    " --set /protocol/loading/min_duration=0.01 --set /protocol/loading/max_duration=0.02"
    " --set /protocol/shear_displacement=0.0002 --set '/protocol/average_window=[0, 0.0001]'";

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
}

TEST(RunFolder, AFinishedRunIsRefusedUnlessForcedAndResumeSaysItIsFinished) {
  const TempDirectory directory("folder_finished");
  const fs::path out = directory.path() / "out";
  fs::create_directories(out);
  write_file(out / "summary.json", R"({"interrupted": false})");
  write_file(out / "bodies.csv", "stale\n");
  write_file(out / "notes.txt", "the user's\n");
  const auto refused = run_shearbox("run " + kTiny + kBrief + " --out " + quoted(out.string()), directory.path());
  EXPECT_EQ(refused.exit_code, 2);
  for (const char* word : {"--out", "finished run", "--force"}) EXPECT_NE(refused.err.find(word), std::string::npos) << refused.err;
  const auto resumed = run_shearbox("run " + kTiny + kBrief + " --out " + quoted(out.string()) + " --resume", directory.path());
  EXPECT_EQ(resumed.exit_code, 0);
  EXPECT_NE(resumed.err.find("finished"), std::string::npos) << resumed.err;
  EXPECT_EQ(read_text(out / "summary.json"), R"({"interrupted": false})");  // untouched
  const auto forced = run_shearbox("run " + kTiny + kBrief + " --out " + quoted(out.string()) + " --force", directory.path());
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_FALSE(fs::exists(out / "bodies.csv"));  // the old run's file is gone (this run writes none)
  EXPECT_TRUE(fs::exists(out / "notes.txt"));    // not a run's file: kept
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json"))["interrupted"], false);
  EXPECT_FALSE(fs::exists(out / "checkpoint.json"));
  const auto both = run_shearbox("run " + kTiny + " --out " + quoted(out.string()) + " --force --resume", directory.path());
  EXPECT_EQ(both.exit_code, 2);
}

TEST(RunFolder, AnUnfinishedRunIsRefusedNamingBothOptionsAndResumeWithoutCheckpointRestarts) {
  const TempDirectory directory("folder_unfinished");
  const fs::path out = directory.path() / "out";
  fs::create_directories(out);
  write_file(out / "series.csv", "t,stage\n0,gro");  // a run killed before its first checkpoint
  const auto refused = run_shearbox("run " + kTiny + kBrief + " --out " + quoted(out.string()), directory.path());
  EXPECT_EQ(refused.exit_code, 2);
  for (const char* word : {"--out", "unfinished", "--resume", "--force"})
    EXPECT_NE(refused.err.find(word), std::string::npos) << refused.err;
  const auto resumed = run_shearbox("run " + kTiny + kBrief + " --out " + quoted(out.string()) + " --resume", directory.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("no checkpoint: the run restarts from the beginning"), std::string::npos) << resumed.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json"))["interrupted"], false);
  EXPECT_EQ(read_text(out / "series.csv").rfind("t,stage,shear_displacement", 0), 0u);
}

// Starts `shearbox ARGUMENTS...` without a shell, its output to `log`.
pid_t spawn_shearbox(std::vector<std::string> arguments, const fs::path& log) {
  arguments.insert(arguments.begin(), SHEARBOX_EXECUTABLE);
  std::vector<char*> argv;
  for (auto& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, SHEARBOX_EXECUTABLE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

// Rows written to a series file so far (0 if there is none yet).
std::size_t series_rows(const fs::path& path) {
  const std::string text = read_text(path);
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  return lines > 0 ? lines - 1 : 0;
}

// Waits (up to a minute) until `ready` holds or the process ends; then sends `signal_number`.
// Returns the wait status.
template <class Ready>
int signal_when(pid_t pid, int signal_number, Ready ready) {
  int status = 0;
  for (int i = 0; i < 60000; ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;  // ended by itself
    if (ready()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(pid, signal_number);
  waitpid(pid, &status, 0);
  return status;
}

std::vector<std::string> run_arguments(const fs::path& out) {
  return {"run", SHEARBOX_SOURCE_DIR "/scenes/tiny.json", "--out", out.string(), "--threads", "1"};
}

// The summary's numbers that describe the result (not the speed of the process that ran it).
nlohmann::json result_figures(nlohmann::json summary) {
  for (const char* key : {"wall_time_s", "sphere_steps_per_s", "body_steps_per_s"})
    summary.erase(key);
  for (auto& [name, stage] : summary["stages"].items()) stage.erase("wall_time_s");
  return summary;
}

void expect_same_run_files(const fs::path& reference, const fs::path& resumed) {
  EXPECT_EQ(read_text(reference / "series.csv"), read_text(resumed / "series.csv"));
  EXPECT_EQ(read_text(reference / "walls.csv"), read_text(resumed / "walls.csv"));
  const auto a = nlohmann::json::parse(read_text(reference / "summary.json"));
  const auto b = nlohmann::json::parse(read_text(resumed / "summary.json"));
  EXPECT_EQ(result_figures(a), result_figures(b));
  EXPECT_EQ(b["interrupted"], false);
  EXPECT_FALSE(fs::exists(resumed / "checkpoint.json"));
}

// A crash (SIGKILL) after a periodic checkpoint: the folder is unfinished; --resume cuts the
// series back to the checkpoint and ends with the files of the run never stopped.
TEST(RunCommandResume, AKilledRunResumesToTheFilesOfAnUninterruptedOne) {
  const TempDirectory directory("resume_kill");
  const fs::path reference = directory.path() / "reference";
  const fs::path out = directory.path() / "out";
  ASSERT_EQ(run_shearbox("run " + kTiny + " --threads 1 --out " + quoted(reference.string()), directory.path()).exit_code, 0);
  auto arguments = run_arguments(out);
  arguments.insert(arguments.end(), {"--checkpoint-every", "0.02"});
  const pid_t pid = spawn_shearbox(arguments, directory.path() / "killed.log");
  ASSERT_GT(pid, 0);
  const int status = signal_when(pid, SIGKILL, [&] { return fs::exists(out / "checkpoint.json"); });
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const auto resumed = run_shearbox("run " + kTiny + " --threads 1 --out " + quoted(out.string()) +
                                        " --resume --checkpoint-every 0.02", directory.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_run_files(reference, out);
}

// SIGTERM mid-run: exit 143, summary.json with "interrupted": true and a checkpoint of the step
// it stopped at; --resume finishes the run as if never stopped.
TEST(RunCommandResume, ATerminatedRunWritesACheckpointAndResumesExactly) {
  const TempDirectory directory("resume_term");
  const fs::path reference = directory.path() / "reference";
  const fs::path out = directory.path() / "out";
  ASSERT_EQ(run_shearbox("run " + kTiny + " --threads 1 --out " + quoted(reference.string()), directory.path()).exit_code, 0);
  const pid_t pid = spawn_shearbox(run_arguments(out), directory.path() / "terminated.log");
  ASSERT_GT(pid, 0);
  // After 40 rows of the series (of about 340).
  const int status = signal_when(pid, SIGTERM, [&] { return series_rows(out / "series.csv") >= 40; });
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 143) << read_text(directory.path() / "terminated.log");
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json"))["interrupted"], true);
  ASSERT_TRUE(fs::exists(out / "checkpoint.json"));
  EXPECT_NE(read_text(directory.path() / "terminated.log").find("continue with --resume"), std::string::npos);
  const auto again = run_shearbox("run " + kTiny + " --threads 1 --out " + quoted(out.string()), directory.path());
  EXPECT_EQ(again.exit_code, 2);  // unfinished: refused without --resume or --force
  const auto resumed = run_shearbox("run " + kTiny + " --threads 1 --out " + quoted(out.string()) + " --resume", directory.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_run_files(reference, out);
}

TEST(RunCommandResume, ACheckpointOfAnotherSceneIsRefused) {
  const TempDirectory directory("resume_other");
  const fs::path out = directory.path() / "out";
  const pid_t pid = spawn_shearbox(run_arguments(out), directory.path() / "terminated.log");
  ASSERT_GT(pid, 0);
  const int status = signal_when(pid, SIGTERM, [&] { return series_rows(out / "series.csv") >= 2; });
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 143);
  const auto resumed = run_shearbox("run " + kTiny + " --out " + quoted(out.string()) +
                                        " --resume --set /protocol/normal_load=40", directory.path());
  EXPECT_EQ(resumed.exit_code, 2);
  EXPECT_NE(resumed.err.find("is of another scene"), std::string::npos) << resumed.err;
}

// A numerical failure stops the run with exit 3; the folder then counts as unfinished (no
// summary), so the failed run is neither taken for a result nor overwritten silently.
TEST(RunCommandResume, ANumericalFailureLeavesAnUnfinishedFolder) {
  const TempDirectory directory("resume_failure");
  const fs::path out = directory.path() / "out";
  const std::string blowup = " --set '/numerics/dem={\"time_step\": 1e-3, \"force_time_step\": true}'";
  const auto failed = run_shearbox("run " + kTiny + " --out " + quoted(out.string()) + blowup, directory.path());
  ASSERT_EQ(failed.exit_code, 3) << failed.err;
  EXPECT_TRUE(fs::exists(out / "series.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const auto again = run_shearbox("run " + kTiny + " --out " + quoted(out.string()) + blowup, directory.path());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
}

// ---- Hostile input -------------------------------------------------------------------------

// 1e12 particles fit a box of 1e5 m but not a machine: refused before any particle is made,
// with the estimate.
TEST(HostileInput, ParticlesBeyondTheMemoryAreRefusedAtOnceWithTheEstimate) {
  const TempDirectory directory("huge_count");
  const auto start = std::chrono::steady_clock::now();
  const auto result = run_shearbox("run " + kTiny + " --out " + quoted((directory.path() / "out").string()) +
                                       " --set /particles/count=1e12 --set /shear_box/length=1e5"
                                       " --set /shear_box/width=1e5 --set /shear_box/upper_height=10"
                                       " --set /shear_box/lower_height=10",
                                   directory.path());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/particles: 1e+12 particles (2e+12 spheres) need an estimated "), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("(1536 bytes a sphere"), std::string::npos) << result.err;
  EXPECT_LT(seconds, 5.0);
  // The same count in the tiny box is refused by the fill estimate of scene validation.
  const auto unfit = run_shearbox("check " + kTiny + " --set /particles/count=1e12", directory.path());
  EXPECT_EQ(unfit.exit_code, 2);
  EXPECT_NE(unfit.err.find("estimated solid volume"), std::string::npos) << unfit.err;
}

TEST(HostileInput, TheMemoryEstimateCountsSpheresAndParticlesGivenByMass) {
  scene::SceneSpec scene = short_tiny();
  const protocol::ParticleMemoryEstimate estimate = protocol::estimate_particle_memory(scene);
  EXPECT_EQ(estimate.spheres, 76.0);  // 38 pairs
  EXPECT_NO_THROW(protocol::check_particle_memory(scene, estimate.bytes));
  EXPECT_THROW(protocol::check_particle_memory(scene, estimate.bytes - protocol::kBytesPerSphere), scene::SceneError);
  scene.particles[0].count.reset();
  scene.particles[0].total_mass = 1.0;  // kg: at least 1 / (mass of the largest pair) pairs
  EXPECT_GT(protocol::estimate_particle_memory(scene).particles, 1000.0);
}

// Every input of the committed corpus (tests/fuzz_corpus, with the crashers fuzz/ found) parses
// or is refused with a SceneError; anything else (another exception, a crash) fails here.
TEST(HostileInput, TheFuzzCorpusParsesOrIsRefusedCleanly) {
  std::size_t inputs = 0;
  for (const auto& entry : fs::directory_iterator(SHEARBOX_SOURCE_DIR "/tests/fuzz_corpus")) {
    const std::string text = read_text(entry.path());
    ++inputs;
    try {
      scene::parse_scene(text);
    } catch (const scene::SceneError& error) {
      EXPECT_GT(error.issues().size(), 0u) << entry.path();
    } catch (const std::exception& error) {
      ADD_FAILURE() << entry.path() << ": not a SceneError: " << error.what();
    }
  }
  EXPECT_GE(inputs, 10u);
}

// Runs `shearbox ARGUMENTS` in `directory`: refused, exit 2, with `message` on stderr.
void expect_refused(const std::string& arguments, const std::string& message, const fs::path& directory) {
  const auto result = run_shearbox(arguments, directory);
  EXPECT_EQ(result.exit_code, 2) << arguments << ": " << result.err;
  EXPECT_NE(result.err.find(message), std::string::npos) << arguments << ": " << result.err;
}

// A tiny initial size makes insertion's grid of cells a particle wide enormous: the estimate
// counts it, so the run is refused at once instead of dying of std::bad_alloc.
TEST(HostileInput, ATinyInitialSizeIsRefusedByTheMemoryEstimate) {
  const TempDirectory directory("tiny_initial_size");
  expect_refused("run " + kTiny + " --out " + quoted((directory.path() / "out").string()) +
                     " --set /protocol/growth/initial_size_factor=1e-6",
                 "cells of the insertion grid", directory.path());
  EXPECT_FALSE(fs::exists(directory.path() / "out" / "series.csv"));
}

// /dev/zero as the checkpoint (a symlink to it): refused as not a regular file, not read forever.
TEST(HostileInput, ACheckpointThatIsADeviceIsRefused) {
  const TempDirectory directory("device_checkpoint");
  const fs::path out = directory.path() / "out";
  fs::create_directories(out);
  write_file(out / "series.csv", "t,stage\n");
  fs::create_symlink("/dev/zero", out / "checkpoint.json");
  expect_refused("run " + kTiny + kBrief + " --out " + quoted(out.string()) + " --resume", "not a regular file",
                 directory.path());
}

// ---- One writer per folder -----------------------------------------------------------------

// Runs `shearbox run tiny --out OUT ...` in the background until its series has a few rows;
// returns its pid (the caller ends it).
pid_t start_live_run(const fs::path& out, const fs::path& log) {
  const pid_t pid = spawn_shearbox(run_arguments(out), log);
  for (int i = 0; i < 60000 && series_rows(out / "series.csv") < 3; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return pid;
}

// A second run, a --resume and a --force on the folder of a live run are refused naming its pid,
// and leave its files alone; the live run then finishes as if alone.
TEST(RunFolder, ALiveRunsFolderIsRefusedToASecondRunAResumeAndAForceNamingItsPid) {
  const TempDirectory directory("folder_live");
  const fs::path out = directory.path() / "out";
  const pid_t pid = start_live_run(out, directory.path() / "live.log");
  ASSERT_GT(pid, 0);
  const std::string holder = "pid " + std::to_string(pid);
  for (const char* option : {"", " --resume", " --force"}) {
    const auto second = run_shearbox("run " + kTiny + " --threads 1 --out " + quoted(out.string()) + option,
                                     directory.path());
    EXPECT_EQ(second.exit_code, 2) << option << ": " << second.err;
    EXPECT_NE(second.err.find(holder), std::string::npos) << option << ": " << second.err;
    EXPECT_TRUE(fs::exists(out / "series.csv")) << option;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_text(directory.path() / "live.log");
  const std::string series = read_text(out / "series.csv");
  EXPECT_EQ(std::count(series.begin(), series.end(), '\0'), 0);
  EXPECT_EQ(series.find("t,stage", 1), std::string::npos);  // one header: one writer
}

// --resume without a checkpoint and --force remove the files the run wrote, not the user's.
TEST(RunFolder, ResumeAndForceKeepTheUsersOwnFiles) {
  const TempDirectory directory("folder_user_files");
  const fs::path out = directory.path() / "out";
  fs::create_directories(out / "vtk");
  write_file(out / "series.csv", "t,stage\n0,gro");
  write_file(out / "vtk" / "mine.pvsm", "<ParaView/>");
  write_file(out / "vtk" / "particles_00000.vtk", "stale");
  const auto resumed = run_shearbox("run " + kTiny + kBrief + " --out " + quoted(out.string()) + " --resume",
                                    directory.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_text(out / "vtk" / "mine.pvsm"), "<ParaView/>");
  EXPECT_FALSE(fs::exists(out / "vtk" / "particles_00000.vtk"));
  const auto forced = run_shearbox("run " + kTiny + kBrief + " --out " + quoted(out.string()) + " --force",
                                   directory.path());
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(read_text(out / "vtk" / "mine.pvsm"), "<ParaView/>");
}

// SIGHUP (a closed terminal, a dropped ssh) stops the run as SIGTERM does: exit 129, an
// interrupted summary and a checkpoint, and --resume finishes it.
TEST(RunCommandResume, SighupStopsTheRunLikeSigterm) {
  const TempDirectory directory("resume_hup");
  const fs::path out = directory.path() / "out";
  const pid_t pid = spawn_shearbox(run_arguments(out), directory.path() / "hup.log");
  ASSERT_GT(pid, 0);
  const int status = signal_when(pid, SIGHUP, [&] { return series_rows(out / "series.csv") >= 3; });
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal, not stopped";
  EXPECT_EQ(WEXITSTATUS(status), 129) << read_text(directory.path() / "hup.log");
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json"))["interrupted"], true);
  EXPECT_TRUE(fs::exists(out / "checkpoint.json"));
}

// ---- Checkpoints that vouch for themselves and for the series ------------------------------

// One changed digit anywhere in a checkpoint (here in the engine's state, where every field
// still reads) is refused by its checksum.
TEST(Checkpoint, AChangedDigitIsRefusedByTheChecksum) {
  const TinyRun stopped = run_tiny(short_tiny(), 0.0, 50);
  ASSERT_EQ(stopped.checkpoints.size(), 1u);
  nlohmann::ordered_json json = nlohmann::ordered_json::parse(stopped.checkpoints[0].text);  // keys kept in order
  ASSERT_NO_THROW(report::parse_run_checkpoint(json.dump()));
  json["engine"]["reals"]["position"][11] = json["engine"]["reals"]["position"][11].get<double>() * (1.0 + 1e-9);
  try {
    report::parse_run_checkpoint(json.dump());
    FAIL() << "a changed checkpoint was read";
  } catch (const scene::SceneError& error) {
    EXPECT_NE(std::string(error.what()).find("/checksum"), std::string::npos) << error.what();
  }
}

// A series changed within the bytes a checkpoint counted is refused by --resume (exit 2), not
// continued into a mix of two runs.
TEST(RunCommandResume, ASeriesChangedBeforeItsCheckpointIsRefused) {
  const TempDirectory directory("resume_changed_series");
  const fs::path out = directory.path() / "out";
  const pid_t pid = spawn_shearbox(run_arguments(out), directory.path() / "terminated.log");
  ASSERT_GT(pid, 0);
  const int status = signal_when(pid, SIGTERM, [&] { return series_rows(out / "series.csv") >= 3; });
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 143);
  std::string series = read_text(out / "series.csv");
  const std::size_t second_row = series.find('\n', series.find('\n') + 1) + 1;
  series[second_row] = series[second_row] == '1' ? '2' : '1';  // the time of the second row
  write_file(out / "series.csv", series);
  expect_refused("run " + kTiny + " --threads 1 --out " + quoted(out.string()) + " --resume",
                 "not those the checkpoint counted", directory.path());
}

// ---- What is checked before the first step --------------------------------------------------

// A packing of another scene (fewer bodies) is refused by --from-state, naming the state file.
TEST(RunCommand, AStateOfAnotherSceneIsRefused) {
  const TempDirectory directory("from_state_other");
  const fs::path state = directory.path() / "state.json";
  const auto saved = run_shearbox("run " + kTiny + kBrief + " --set /particles/count=20 --out " +
                                      quoted((directory.path() / "small").string()) + " --save-state " +
                                      quoted(state.string()),
                                  directory.path());
  ASSERT_EQ(saved.exit_code, 0) << saved.err;
  const auto refused = run_shearbox("run " + kTiny + kBrief + " --out " + quoted((directory.path() / "out").string()) +
                                        " --from-state " + quoted(state.string()),
                                    directory.path());
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("/packing_identity"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("20 bodies"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(directory.path() / "out" / "series.csv"));
  const auto same = run_shearbox("run " + kTiny + kBrief + " --set /particles/count=20 --out " +
                                     quoted((directory.path() / "same").string()) + " --from-state " +
                                     quoted(state.string()),
                                 directory.path());
  EXPECT_EQ(same.exit_code, 0) << same.err;
}

// --save-state into a folder that does not exist is refused before growth, not after loading.
TEST(RunCommand, AnUnwritableSaveStateIsRefusedBeforeTheFirstStep) {
  const TempDirectory directory("save_state_unwritable");
  const fs::path out = directory.path() / "out";
  expect_refused("run " + kTiny + " --out " + quoted(out.string()) + " --save-state " +
                     quoted((directory.path() / "no" / "such" / "state.json").string()),
                 "--save-state", directory.path());
  EXPECT_FALSE(fs::exists(out / "series.csv"));
}

TEST(RunCommand, ANanCheckpointIntervalIsRefused) {
  const TempDirectory directory("checkpoint_nan");
  expect_refused("run " + kTiny + " --out " + quoted((directory.path() / "out").string()) + " --checkpoint-every nan",
                 "--checkpoint-every", directory.path());
}

// The tiny scene's 76 spheres are too few to share out: the summary says 1 thread ran, not the
// 2 asked for.
TEST(RunCommand, TheSummaryReportsTheThreadsThatRan) {
  const TempDirectory directory("threads_used");
  const fs::path out = directory.path() / "out";
  const auto result = run_shearbox("run " + kTiny + kBrief + " --threads 2 --out " + quoted(out.string()),
                                   directory.path());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json"))["threads"], 1);
}

// ---- The physics does not depend on the output interval ---------------------------------------

// The escape check and loading's convergence run on their own cadence: a record interval four
// times coarser writes fewer rows but gives the same run (the figures taken over steps, not
// over records, bit for bit).
TEST(DirectShearCadence, TwoOutputIntervalsGiveTheSameRun) {
  auto run_with_interval = [](const std::string& interval) {
    scene::SceneSpec scene = scene::load_scene(SHEARBOX_SOURCE_DIR "/scenes/tiny.json",
                                               {{"/protocol/shear_displacement", "0.001"},
                                                {"/protocol/average_window", "[2e-4, 8e-4]"},
                                                {"/output/interval", interval}});
    return run_tiny(scene, 0.0, 0);
  };
  const TinyRun fine = run_with_interval("1e-3");
  const TinyRun coarse = run_with_interval("4e-3");
  EXPECT_GT(fine.records.size(), coarse.records.size());
  const auto& a = fine.result;
  const auto& b = coarse.result;
  for (std::size_t s = 0; s < a.stages.size(); ++s) EXPECT_EQ(a.stages[s].steps, b.stages[s].steps) << "stage " << s;
  EXPECT_EQ(a.loading_converged, b.loading_converged);
  EXPECT_EQ(a.plate_z_after_loading, b.plate_z_after_loading);
  EXPECT_EQ(a.packing_fraction, b.packing_fraction);
  EXPECT_EQ(a.coordination_number, b.coordination_number);
  EXPECT_EQ(a.mu_b_mean, b.mu_b_mean);
  EXPECT_EQ(a.dilation_final, b.dilation_final);
  EXPECT_EQ(a.escaped_particles, b.escaped_particles);
}

}  // namespace
}  // namespace shearbox
