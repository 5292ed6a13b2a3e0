// `shearbox sweep`: the study file (expansion, errors by JSON pointer), the Mohr-Coulomb fit,
// the mean curve, and the command on tiny members: table and report, resume, failed members,
// SIGTERM, two MPI ranks.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "cli_test_support.h"
#include "study/run_folder.h"
#include "study/study_spec.h"
#include "study/sweep_report.h"
#include "study/sweep_results.h"
#include "scene/scene_error.h"

namespace shearbox {
namespace {

namespace fs = std::filesystem;
using testing_support::read_text;
using testing_support::run_shearbox;
using testing_support::TempDirectory;

// The issues of a bad study, one text per issue.
std::string study_errors(const std::string& json) {
  try {
    study::parse_study(json, "/studies/study.json");
  } catch (const scene::SceneError& error) {
    std::string text;
    for (const auto& issue : error.issues()) text += issue.text() + "\n";
    return text;
  }
  return "";
}

TEST(StudySpec, CartesianProductExpandsPointMajorWithTheLastAxisFastest) {
  const study::StudySpec study = study::parse_study(
      R"({"scene": "../quick.json", "overrides": {"/scale/alpha": [1, 4], "/protocol/normal_load": [10, 20, 30]},
          "set": {"/numerics/dem/threads": 1}, "packings": 3, "first_seed": 7})",
      "/studies/study.json");
  EXPECT_EQ(study.scene_path, fs::path("/quick.json"));
  ASSERT_EQ(study.points.size(), 6u);
  EXPECT_EQ(study.axes, (std::vector<std::string>{"/scale/alpha", "/protocol/normal_load"}));
  EXPECT_EQ(study.points[1].label(), "alpha=1 normal_load=20");
  EXPECT_EQ(study.points[3].label(), "alpha=4 normal_load=10");
  EXPECT_EQ(study.summary_axis, "/scale/alpha");
  EXPECT_EQ(study.summary_curves, std::vector<std::string>{"/protocol/normal_load"});

  const std::vector<study::StudyMember> members = study::expand_members(study);
  ASSERT_EQ(members.size(), 18u);
  EXPECT_EQ(members[4].name, "p01_seed8");
  EXPECT_EQ(members[4].point, 1u);
  EXPECT_EQ(members[4].set_arguments, (std::vector<std::string>{"/numerics/dem/threads=1", "/scale/alpha=1",
                                                                "/protocol/normal_load=20", "/seed=8"}));
}

TEST(StudySpec, ListOfPointsMayLeaveAxesAtTheBaseValue) {
  const study::StudySpec study = study::parse_study(
      R"({"scene": "s.json", "overrides": [{"/a": 1, "/b": "linear"}, {"/b": "hertz"}]})", "study.json");
  ASSERT_EQ(study.points.size(), 2u);
  EXPECT_EQ(study.axes, (std::vector<std::string>{"/a", "/b"}));
  EXPECT_EQ(study.points[1].find("/a"), nullptr);
  EXPECT_EQ(study.points[0].label(), "a=1 b=linear");
  EXPECT_EQ(study::expand_members(study)[0].set_arguments[1], "/b=\"linear\"");
}

TEST(StudySpec, BadFieldsAreNamedByTheirPointer) {
  const std::string errors = study_errors(
      R"({"overrides": {"/scale/alpha": 4, "seed": [1]}, "packings": 2, "backnd": "dem",
          "set": {"/seed": 3}, "summary_axis": "/nowhere"})");
  EXPECT_NE(errors.find("/scene: is required"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/overrides/~1scale~1alpha: must be an array"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/overrides/seed: must be keyed by a JSON pointer"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/packings: must be"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/set/~1seed: /seed is set by \"packings\""), std::string::npos) << errors;
  EXPECT_NE(errors.find("/summary_axis: must be one of the pointers"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/backnd: unknown key"), std::string::npos) << errors;
}

TEST(MohrCoulomb, RecoversTheEnvelopeOfExactPoints) {
  const double tan_phi = std::tan(32.0 * std::acos(-1.0) / 180.0);
  std::vector<double> sigma{5e3, 50e3, 500e3}, tau;
  for (const double s : sigma) tau.push_back(2e3 + s * tan_phi);
  const auto fit = study::fit_mohr_coulomb(sigma, tau);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->friction_angle_deg, 32.0, 1e-9);
  EXPECT_NEAR(fit->cohesion, 2e3, 1e-6);
  EXPECT_NEAR(fit->r_squared, 1.0, 1e-12);
  EXPECT_FALSE(study::fit_mohr_coulomb({5e3, 5e3}, {1e3, 2e3}));  // one normal stress: no envelope
}

TEST(MeanShearCurve, AveragesOnTheCommonRangeOfXStar) {
  report::ShearCurve a{.x_star = {0.0, 1.0, 2.0}, .z_star = {0.0, 0.0, 0.0}, .mu_b = {0.0, 1.0, 2.0}};
  report::ShearCurve b{.x_star = {0.0, 0.5, 1.5}, .z_star = {0.0, 0.5, 1.5}, .mu_b = {1.0, 1.0, 1.0}};
  const study::MeanCurve mean = study::mean_shear_curve({a, b}, 4);
  ASSERT_EQ(mean.x_star.size(), 4u);
  EXPECT_DOUBLE_EQ(mean.x_star.back(), 1.5);  // b ends there
  EXPECT_NEAR(mean.mu_b[2], (1.0 + 1.0) / 2.0, 1e-12);  // x* = 1: a gives 1, b gives 1
  EXPECT_NEAR(mean.z_star[3], (0.0 + 1.5) / 2.0, 1e-12);
}

// A study of `points` on the tiny scene with stages cut short (about a second per member). The
// scene is tiny.json without its time_step_fraction (the default, the same 0.1), so that a point
// may give a time_step.
fs::path write_tiny_study(const fs::path& directory, const std::string& points, const std::string& extra = "") {
  std::string scene = read_text(fs::path(SHEARBOX_SOURCE_DIR) / "scenes/tiny.json");
  const std::string fraction = R"("dem": {"time_step_fraction": 0.1})";
  scene.replace(scene.find(fraction), fraction.size(), R"("dem": {})");
  std::ofstream(directory / "tiny_scene.json") << scene;
  const fs::path path = directory / "study.json";
  std::ofstream(path) << R"({"scene": "tiny_scene.json", "overrides": )" << points
                      << R"(, "set": {"/numerics/dem/threads": 1, "/protocol/growth/duration": 0.02,
      "/protocol/growth/settle_time": 0.005, "/protocol/loading/ramp_duration": 0.005,
      "/protocol/loading/min_duration": 0.01, "/protocol/loading/max_duration": 0.02,
      "/protocol/shear_displacement": 0.0003, "/protocol/average_window": [0, 0.0003]})"
                      << extra << "}";
  return path;
}

std::vector<std::string> table_rows(const fs::path& table) {
  std::vector<std::string> rows;
  std::ifstream file(table);
  for (std::string line; std::getline(file, line);) rows.push_back(line);
  return rows;
}

TEST(SweepCommand, RunsEveryMemberThenResumesOnlyTheUnfinished) {
  TempDirectory temp("sweep_resume");
  const fs::path study = write_tiny_study(temp.path(), R"({"/protocol/normal_load": [31.25]})");
  const fs::path out = temp.path() / "out";
  const std::string command = "sweep '" + study.string() + "' --out '" + out.string() + "' --jobs 2";
  const auto first = run_shearbox(command, temp.path());
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  const auto rows = table_rows(out / "table.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("member,point,/protocol/normal_load,seed,mu_b_mean,", 0), 0u) << rows[0];
  for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_NE(rows[r].find(",0,finished"), std::string::npos) << rows[r];
  // The force-chain columns come from each member's summary.json.
  EXPECT_NE(rows[0].find(",max_overlap_ratio,strong_fraction,tail_decay_rate,mean_chain_bodies,longest_chain_span,"),
            std::string::npos)
      << rows[0];
  const auto member = nlohmann::json::parse(read_text(out / "members/p00_seed1/summary.json"));
  EXPECT_NE(rows[1].find(fmt::format(",{:.17g},", member["force_chains"]["strong_fraction"].get<double>())),
            std::string::npos)
      << rows[1];
  // So do the lab's columns (summary.json "lab", "fabric").
  EXPECT_NE(rows[0].find(",tau_peak,sigma_peak,phi_peak_deg,shear_displacement_at_peak,tau_residual,sigma_residual,"
                         "phi_residual_deg,psi_max_deg,fabric_anisotropy,coordination_per_clump,"),
            std::string::npos)
      << rows[0];
  EXPECT_NE(rows[1].find(fmt::format(",{:.17g},", member["lab"]["tau_peak"].get<double>())), std::string::npos)
      << rows[1];
  EXPECT_NE(rows[1].find(fmt::format(",{:.17g},", member["fabric"]["final"]["anisotropy"].get<double>())),
            std::string::npos)
      << rows[1];
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("| normal_load=31.25 | 3 |"), std::string::npos) << report;

  // Seed 2 left unfinished: only it runs again, the others keep their files.
  const auto kept = fs::last_write_time(out / "members/p00_seed1/summary.json");
  fs::remove(out / "members/p00_seed2/summary.json");
  const auto second = run_shearbox(command, temp.path());
  ASSERT_EQ(second.exit_code, 0) << second.out << second.err;
  EXPECT_NE(second.out.find("2 of 3 members already finished"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("start p00_seed2"), std::string::npos) << second.out;
  EXPECT_EQ(second.out.find("start p00_seed1"), std::string::npos) << second.out;
  EXPECT_EQ(fs::last_write_time(out / "members/p00_seed1/summary.json"), kept);
  EXPECT_TRUE(study::run_finished(out / "members/p00_seed2"));

  // Another study into the same folder is refused.
  fs::create_directories(temp.path() / "other");
  const fs::path other = write_tiny_study(temp.path() / "other", R"({"/protocol/normal_load": [40]})");
  const auto refused = run_shearbox("sweep '" + other.string() + "' --out '" + out.string() + "'", temp.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("holds another sweep"), std::string::npos) << refused.err;
}

TEST(SweepCommand, AFailedMemberIsRecordedAndDoesNotStopTheOthers) {
  TempDirectory temp("sweep_failed");
  // A time step far above the critical one passes the scene's validation and fails in the run.
  const fs::path study = write_tiny_study(temp.path(), R"([{}, {"/numerics/dem/time_step": 0.01}])");
  const fs::path out = temp.path() / "out";
  const auto result = run_shearbox("sweep '" + study.string() + "' --out '" + out.string() + "' --jobs 2", temp.path());
  EXPECT_EQ(result.exit_code, 4) << result.out << result.err;
  const auto rows = table_rows(out / "table.csv");
  ASSERT_EQ(rows.size(), 7u);
  for (std::size_t r = 1; r <= 3; ++r) EXPECT_NE(rows[r].find(",0,finished"), std::string::npos) << rows[r];
  for (std::size_t r = 4; r <= 6; ++r) EXPECT_NE(rows[r].find(",2,failed"), std::string::npos) << rows[r];
  EXPECT_NE(read_text(out / "report.md").find("`p01_seed1` (time_step=0.01): failed, exit code 2"), std::string::npos);
  EXPECT_FALSE(read_text(out / "logs/p01_seed1.log").empty());
}

TEST(SweepCommand, BadStudyOrMemberSceneIsExitTwoNamingTheField) {
  TempDirectory temp("sweep_bad");
  const fs::path study = write_tiny_study(temp.path(), R"({"/protocol/normal_load": [-1]})");
  const auto member = run_shearbox("sweep '" + study.string() + "' --out '" + (temp.path() / "out").string() + "'",
                                   temp.path());
  EXPECT_EQ(member.exit_code, 2);
  EXPECT_NE(member.err.find("/protocol/normal_load: must be >= 0 (got -1) (member p00_seed1"), std::string::npos)
      << member.err;
  EXPECT_FALSE(fs::exists(temp.path() / "out"));

  const fs::path bad = write_tiny_study(temp.path(), R"({"/protocol/normal_load": 31})", R"(, "backend": "lammps")");
  const auto study_error = run_shearbox("sweep '" + bad.string() + "' --out '" + (temp.path() / "out").string() + "'",
                                        temp.path());
  EXPECT_EQ(study_error.exit_code, 2);
  EXPECT_NE(study_error.err.find("error: /overrides/~1protocol~1normal_load: must be an array"), std::string::npos)
      << study_error.err;
}

TEST(SweepCommand, SigtermStopsTheMembersAndARerunContinuesThem) {
  TempDirectory temp("sweep_sigterm");
  // A slower shear (3 mm at 1.5 mm/s: about 4 s a member on an idle machine, 0.4 s before it):
  // the signal arrives half a second after both members have opened their series, whatever the
  // machine's load.
  const fs::path study = write_tiny_study(
      temp.path(), R"({"/protocol/shear_displacement": [0.003], "/protocol/shear_velocity": [0.0015]})");
  const fs::path out = temp.path() / "out";
  const std::string arguments = "sweep '" + study.string() + "' --out '" + out.string() + "' --jobs 2";
  const std::string started = "[ -e '" + (out / "members/p00_seed1/series.csv").string() + "' ] && [ -e '" +
                              (out / "members/p00_seed2/series.csv").string() + "' ]";
  const std::string script = std::string("'") + SHEARBOX_EXECUTABLE + "' " + arguments +
                             " >/dev/null 2>&1 & pid=$!; for i in $(seq 600); do " + started +
                             " && break; sleep 0.1; done; sleep 0.5; kill -TERM $pid; wait $pid; echo $? > '" +
                             (temp.path() / "rc").string() + "'";
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(read_text(temp.path() / "rc"), "143\n");
  const auto rows = table_rows(out / "table.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NE(rows[1].find(",interrupted"), std::string::npos) << rows[1];
  EXPECT_NE(rows[3].find(",not_run"), std::string::npos) << rows[3];
  EXPECT_NE(read_text(out / "members/p00_seed1/summary.json").find("\"interrupted\": true"), std::string::npos);
  EXPECT_FALSE(study::run_finished(out / "members/p00_seed1"));

  // The rerun continues the interrupted members (--resume, the log appended) and runs the third.
  const auto rerun = run_shearbox(arguments, temp.path());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.out << rerun.err;
  for (const char* name : {"p00_seed1", "p00_seed2", "p00_seed3"})
    EXPECT_TRUE(study::run_finished(out / "members" / name)) << name;
  EXPECT_NE(read_text(out / "logs/p00_seed1.log").find("interrupted"), std::string::npos);
}

// A rerun after the study's scene changed would mix two scenes in one table: refused naming the
// members, unless --force, which reruns them afresh.
TEST(SweepCommand, ARerunAfterTheSceneChangedIsRefusedUnlessForced) {
  TempDirectory temp("sweep_changed");
  const fs::path study = write_tiny_study(temp.path(), R"({"/protocol/normal_load": [31.25]})");
  const fs::path out = temp.path() / "out";
  const std::string command = "sweep '" + study.string() + "' --out '" + out.string() + "' --jobs 2";
  ASSERT_EQ(run_shearbox(command, temp.path()).exit_code, 0);
  std::string scene = read_text(temp.path() / "tiny_scene.json");
  ASSERT_NE(scene.find("\"restitution\": 0.7"), std::string::npos);
  scene.replace(scene.find("\"restitution\": 0.7"), 18, "\"restitution\": 0.6");
  std::ofstream(temp.path() / "tiny_scene.json") << scene;
  const auto refused = run_shearbox(command, temp.path());
  EXPECT_EQ(refused.exit_code, 2) << refused.out << refused.err;
  EXPECT_NE(refused.err.find("p00_seed1, p00_seed2, p00_seed3 changed"), std::string::npos) << refused.err;
  const auto forced = run_shearbox(command + " --force", temp.path());
  ASSERT_EQ(forced.exit_code, 0) << forced.out << forced.err;
  EXPECT_NE(forced.out.find("start p00_seed1"), std::string::npos) << forced.out;
  EXPECT_EQ(forced.out.find("already finished"), std::string::npos) << forced.out;
  EXPECT_EQ(run_shearbox(command, temp.path()).exit_code, 0);  // recorded: the same scene now
}

// kill -9 of a sweep takes its running member with it: no orphan goes on writing the folder a
// rerun would resume.
TEST(SweepCommand, AKilledSweepLeavesNoMemberRunning) {
  TempDirectory temp("sweep_killed");
  const fs::path study = write_tiny_study(
      temp.path(), R"({"/protocol/shear_displacement": [0.003], "/protocol/shear_velocity": [0.0015]})");
  const fs::path out = temp.path() / "out";
  const fs::path member = out / "members/p00_seed1";
  const std::string script = std::string("'") + SHEARBOX_EXECUTABLE + "' sweep '" + study.string() + "' --out '" +
                             out.string() + "' >/dev/null 2>&1 & pid=$!; for i in $(seq 600); do [ -e '" +
                             (member / "series.csv").string() + "' ] && break; sleep 0.1; done; sleep 0.3; " +
                             "kill -KILL $pid; wait $pid; exit 0";
  ASSERT_EQ(std::system(script.c_str()), 0);
  const std::string holder = read_text(member / "run.lock");
  ASSERT_FALSE(holder.empty()) << "the member never locked its folder";
  const std::string stat = "/proc/" + holder.substr(0, holder.find('\n')) + "/stat";
  // Gone (or a zombie waiting for init to reap it) within a few seconds.
  auto alive = [&] {
    const std::string text = read_text(stat);
    const std::size_t paren = text.rfind(')');
    return !text.empty() && paren != std::string::npos && text.compare(paren + 2, 1, "Z") != 0;
  };
  for (int i = 0; i < 50 && alive(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(alive()) << "member " << holder << " outlived its sweep";
}

#ifdef SHEARBOX_MPIEXEC
TEST(SweepCommand, TwoMpiRanksShareTheMembersAndRankZeroWritesTheTable) {
  TempDirectory temp("sweep_mpi");
  const fs::path study = write_tiny_study(temp.path(), R"({"/protocol/normal_load": [31.25]})");
  const fs::path out = temp.path() / "out";
  const std::string command = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 '") +
                              SHEARBOX_MPIEXEC + "' -np 2 --oversubscribe '" + SHEARBOX_EXECUTABLE + "' sweep '" +
                              study.string() + "' --out '" + out.string() + "' > '" +
                              (temp.path() / "mpi.txt").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(temp.path() / "mpi.txt");
  const std::string log = read_text(temp.path() / "mpi.txt");
  EXPECT_NE(log.find("[rank 0]: start p00_seed1"), std::string::npos) << log;
  EXPECT_NE(log.find("[rank 1]: start p00_seed2"), std::string::npos) << log;
  EXPECT_NE(log.find("[rank 0]: start p00_seed3"), std::string::npos) << log;
  const auto rows = table_rows(out / "table.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_NE(rows[r].find(",0,finished"), std::string::npos) << rows[r];
}
#endif

}  // namespace
}  // namespace shearbox
