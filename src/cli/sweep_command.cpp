// shearbox sweep STUDY --out DIR [--jobs N]: every member of a study (a point of overrides on one
// packing) as its own `shearbox run` into DIR/members/NAME, N at a time, then DIR/table.csv and
// DIR/report.md. Under mpirun (built with MPI) the members are dealt round-robin over the ranks;
// DIR must then be on a file system every rank sees, and rank 0 writes the table and the report.
//
// Resume: a member folder is finished iff it holds summary.json with "interrupted" false; running
// the same sweep into the same DIR again skips the finished members and continues the unfinished
// ones with `shearbox run --resume` (from their last checkpoint, from the start without one).
// DIR/sweep.json records the members' arguments, so a DIR made by another study is refused
// instead of mixed.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/backends.h"
#include "cli/commands.h"
#include "cli/interrupts.h"
#include "report/atomic_file.h"
#include "study/run_directory.h"
#include "study/run_folder.h"
#include "study/study_spec.h"
#include "report/subprocess.h"
#include "study/sweep_report.h"
#include "study/sweep_results.h"
#include "scene/json_reader.h"
#include "scene/scene_error.h"
#include "scene/scene_parser.h"

#ifdef SHEARBOX_HAVE_MPI
#include <mpi.h>
#endif

namespace shearbox::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using study::MemberOutcome;
using study::MemberStatus;

// Some members failed (the others ran): the sweep's own exit code.
constexpr int kExitMembersFailed = 4;

struct SweepOptions {
  std::string study_path;
  std::string out_directory;
  int jobs = 1;
  bool force = false;  // rerun the members whose scene changed since they ran
};

// What a member's figures need from its resolved scene.
struct MemberScene {
  std::array<double, 2> average_window{};  // m
  double box_area = 0.0;                   // m^2
  std::string hash;                        // scene::scene_hash of the resolved scene
};

// Loads every member's scene (base + overrides) so a bad override stops the sweep before any run.
std::vector<MemberScene> check_member_scenes(const study::StudySpec& study,
                                             const std::vector<study::StudyMember>& members) {
  std::vector<MemberScene> scenes;
  std::vector<scene::SceneIssue> issues;
  for (const auto& member : members) {
    try {
      const scene::SceneSpec spec = scene::load_scene(study.scene_path.string(), to_overrides(member.set_arguments));
      if (spec.protocol.type != scene::ProtocolType::direct_shear || !spec.shear_box)
        throw scene::SceneError(std::vector<scene::SceneIssue>{{"/scene", "a sweep's figures need a direct_shear scene"}});
      scenes.push_back(
          {spec.protocol.average_window, spec.shear_box->length * spec.shear_box->width, scene::scene_hash(spec)});
    } catch (const scene::SceneError& error) {
      for (const auto& issue : error.issues())
        issues.push_back({issue.pointer, issue.reason + " (member " + member.name + ", scene " +
                                             study.scene_path.string() + ")"});
      if (issues.size() > 20) break;  // the same mistake in every member says nothing more
    }
  }
  if (!issues.empty()) throw scene::SceneError(issues);
  return scenes;
}

// The members' arguments as JSON: what makes two sweeps into one DIR the same sweep; and, under
// "scene_hashes", each member's resolved scene, which tells a changed scene file from the same.
nlohmann::json describe_sweep(const study::StudySpec& study, const std::vector<study::StudyMember>& members,
                              const std::vector<MemberScene>& scenes) {
  nlohmann::json description{
      {"scene", study.scene_path.string()}, {"backend", study.backend}, {"run_arguments", study.run_arguments}};
  for (std::size_t m = 0; m < members.size(); ++m) {
    description["members"][members[m].name] = members[m].set_arguments;
    description["scene_hashes"][members[m].name] = scenes[m].hash;
  }
  return description;
}

// Claims DIR for this sweep (refusing another sweep's) and returns the members whose scene hash
// differs from the one recorded when they ran: refused unless `force`, then rerun afresh.
std::vector<std::string> claim_directory(const fs::path& directory, const nlohmann::json& description, bool force,
                                         bool write) {
  const fs::path record = directory / "sweep.json";
  std::vector<std::string> changed;
  if (fs::exists(record)) {
    nlohmann::json existing;
    try {
      existing = nlohmann::json::parse(scene::read_text_file(record.string(), "sweep record"));
    } catch (const nlohmann::json::exception&) {
      // An unreadable record is not this sweep's: refused below like another one.
    }
    nlohmann::json recorded_hashes = existing.is_object() ? existing["scene_hashes"] : nlohmann::json();
    if (existing.is_object()) existing.erase("scene_hashes");
    nlohmann::json arguments = description;
    arguments.erase("scene_hashes");
    if (existing != arguments)
      throw std::invalid_argument("--out: " + directory.string() +
                                  " holds another sweep (its sweep.json lists other members or arguments); "
                                  "choose another folder");
    // A record without hashes (an older shearbox) vouches for nothing: it is completed below.
    for (const auto& [name, hash] : description["scene_hashes"].items())
      if (recorded_hashes.is_object() && recorded_hashes.contains(name) && recorded_hashes[name] != hash)
        changed.push_back(name);
    if (!changed.empty() && !force)
      throw std::invalid_argument(fmt::format(
          "--out: {}: the scene of member{} {} changed since {} ran (scene_hash {} recorded, {} now); "
          "pass --force to rerun {}, or choose another folder",
          directory.string(), changed.size() > 1 ? "s" : "", fmt::join(changed, ", "),
          changed.size() > 1 ? "they" : "it", recorded_hashes[changed.front()].dump(),
          description["scene_hashes"][changed.front()].dump(), changed.size() > 1 ? "them" : "it"));
    if (recorded_hashes == description["scene_hashes"]) return changed;
  }
  if (write) report::write_file_atomically(record.string(), description.dump(2) + "\n");
  return changed;
}

// One member running as a child process.
struct RunningMember {
  std::size_t member = 0;
  pid_t pid = 0;
  Clock::time_point start;
};

// `text` with each placeholder replaced by its value.
std::string expand_placeholders(std::string text, const std::vector<std::pair<std::string, std::string>>& values) {
  for (const auto& [placeholder, value] : values)
    for (std::size_t at = 0; (at = text.find(placeholder, at)) != std::string::npos; at += value.size())
      text.replace(at, placeholder.size(), value);
  return text;
}

// Starts `shearbox run` for the member; an unfinished run in its folder is continued (--resume)
// and its log appended to, unless `afresh` (its scene changed: --force). The member dies with
// the sweep, so no orphan writes on after a `kill -9` of the sweep.
pid_t spawn_member(const study::StudySpec& study, const study::StudyMember& member, const fs::path& directory,
                   bool afresh) {
  const fs::path out = directory / "members" / member.name;
  const fs::path log = directory / "logs" / (member.name + ".log");
  const bool resume = fs::exists(out) && !afresh;
  std::vector<std::string> argv{"/proc/self/exe", "run", study.scene_path.string(), "--out", out.string(),
                                "--backend", study.backend};
  if (resume) argv.push_back("--resume");
  if (afresh) argv.push_back("--force");
  for (const std::string& argument : study.run_arguments)
    argv.push_back(expand_placeholders(argument, {{"{seed}", std::to_string(member.seed)},
                                                  {"{dir}", directory.string()},
                                                  {"{member}", out.string()}}));
  for (const auto& set : member.set_arguments) {
    argv.push_back("--set");
    argv.push_back(set);
  }
  report::ProcessOptions options;
  options.stdout_path = log;
  options.append_output = resume;
  options.stderr_to_stdout = true;
  options.stdin_from_null = true;
  options.die_with_parent = true;
  try {
    return report::spawn_process(argv, options);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error("member " + member.name + ": " + error.what());
  }
}

// The outcome of a child from its wait status.
MemberOutcome outcome_of(int status, double wall_time_s) {
  MemberOutcome outcome;
  outcome.wall_time_s = wall_time_s;
  if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
  if (outcome.exit_code == kExitOk) {
    outcome.status = MemberStatus::finished;
  } else if (outcome.exit_code == 129 || outcome.exit_code == 130 || outcome.exit_code == 143 || WIFSIGNALED(status)) {
    outcome.status = MemberStatus::interrupted;
  } else {
    outcome.status = MemberStatus::failed;
  }
  return outcome;
}

// Runs `mine` (member indices) `jobs` at a time; on SIGINT/SIGTERM forwards the signal to the
// running members, waits for them, starts no other. `on_done(member)` follows each member's end.
template <typename OnDone>
void run_members(const study::StudySpec& study, const std::vector<study::StudyMember>& members,
                 const std::vector<std::size_t>& mine, const std::vector<bool>& afresh, const fs::path& directory,
                 int jobs, const std::string& rank_tag,
                 std::vector<MemberOutcome>& outcomes, const std::atomic<int>& stop, OnDone&& on_done) {
  std::vector<RunningMember> running;
  std::size_t next = 0;
  bool forwarded = false;
  while (next < mine.size() || !running.empty()) {
    if (stop.load() != 0 && !forwarded) {
      for (const auto& child : running) kill(child.pid, stop.load());
      forwarded = true;
    }
    if (stop.load() == 0 && next < mine.size() && running.size() < static_cast<std::size_t>(jobs)) {
      const std::size_t m = mine[next++];
      std::cout << fmt::format("sweep{}: start {} ({})", rank_tag, members[m].name,
                               study.points[members[m].point].label())
                << std::endl;
      running.push_back({m, spawn_member(study, members[m], directory, afresh[m]), Clock::now()});
      continue;
    }
    if (stop.load() != 0 && running.empty()) break;
    bool reaped = false;
    for (auto child = running.begin(); child != running.end();) {
      int status = 0;
      if (waitpid(child->pid, &status, WNOHANG) != child->pid) {
        ++child;
        continue;
      }
      const double wall_time = std::chrono::duration<double>(Clock::now() - child->start).count();
      outcomes[child->member] = outcome_of(status, wall_time);
      study::write_exit_record(directory / "logs" / (members[child->member].name + ".json"), outcomes[child->member]);
      std::cout << fmt::format("sweep{}: {} {} after {:.1f} s (exit {})", rank_tag, members[child->member].name,
                               study::status_name(outcomes[child->member].status), wall_time,
                               outcomes[child->member].exit_code)
                << std::endl;
      on_done(child->member);
      child = running.erase(child);
      reaped = true;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The ranks of an MPI launch (rank 0 of 1 without one). MPI starts only when a launcher set the
// environment, so a plain `shearbox sweep` never needs mpirun.
class Ranks {
 public:
  Ranks() {
    const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
#ifdef SHEARBOX_HAVE_MPI
    if (launched) {
      MPI_Init(nullptr, nullptr);
      MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
      MPI_Comm_size(MPI_COMM_WORLD, &size_);
      initialised_ = true;
    }
#else
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (launched && size && std::atoi(size) > 1)
      throw std::invalid_argument("sweep: started by mpirun, but this shearbox was built without MPI "
                                  "(install libopenmpi-dev and reconfigure)");
#endif
  }
  ~Ranks() {
#ifdef SHEARBOX_HAVE_MPI
    if (initialised_) MPI_Finalize();
#endif
  }
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0 receives every rank's outcomes (each member is run by one rank); others keep theirs.
  void gather(std::vector<MemberOutcome>& outcomes, const std::vector<std::size_t>& mine) const {
#ifdef SHEARBOX_HAVE_MPI
    if (!initialised_) return;
    // Per member (exit code, wall time, status); a rank fills only its own, the others are
    // lowest() so a max-reduction picks the owner's.
    const std::size_t n = outcomes.size();
    std::vector<double> local(3 * n, std::numeric_limits<double>::lowest()), global(3 * n);
    for (const std::size_t m : mine) {
      local[3 * m] = outcomes[m].exit_code;
      local[3 * m + 1] = outcomes[m].wall_time_s;
      local[3 * m + 2] = static_cast<double>(outcomes[m].status);
    }
    MPI_Reduce(local.data(), global.data(), static_cast<int>(3 * n), MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    if (rank_ != 0) return;
    for (std::size_t m = 0; m < n; ++m) {
      outcomes[m].exit_code = static_cast<int>(global[3 * m]);
      outcomes[m].wall_time_s = global[3 * m + 1];
      outcomes[m].status = static_cast<MemberStatus>(static_cast<int>(global[3 * m + 2]));
    }
#else
    (void)outcomes;
    (void)mine;
#endif
  }

  // The largest of the ranks' values, on every rank (the exit code of an interrupted rank).
  int max_over_ranks(int value) const {
#ifdef SHEARBOX_HAVE_MPI
    if (initialised_) {
      int result = value;
      MPI_Allreduce(&value, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
      return result;
    }
#endif
    return value;
  }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialised_ = false;
};

std::string regenerate_command(const SweepOptions& options) {
  return fmt::format("shearbox sweep {} --out {} --jobs {}", options.study_path, options.out_directory, options.jobs);
}

int sweep(const SweepOptions& options) {
  const study::StudySpec study = study::load_study(options.study_path);
  const std::vector<std::string> backends = backend_names();
  if (std::find(backends.begin(), backends.end(), study.backend) == backends.end())
    throw scene::SceneError(std::vector<scene::SceneIssue>{{"/backend", "must be one of " + fmt::format("{}", fmt::join(backends, ", ")) +
                                              " (got \"" + study.backend + "\")"}});
  const std::vector<study::StudyMember> members = study::expand_members(study);
  const std::vector<MemberScene> scenes = check_member_scenes(study, members);

  Ranks ranks;
  const fs::path directory = options.out_directory;
  fs::create_directories(directory / "members");
  fs::create_directories(directory / "logs");
  const std::vector<std::string> changed =
      claim_directory(directory, describe_sweep(study, members, scenes), options.force, ranks.rank() == 0);
  std::vector<bool> afresh(members.size(), false);
  std::vector<std::string> live;
  for (std::size_t m = 0; m < members.size(); ++m) {
    afresh[m] = std::find(changed.begin(), changed.end(), members[m].name) != changed.end();
    if (study::run_folder_locked((directory / "members" / members[m].name).string())) live.push_back(members[m].name);
  }
  if (!live.empty())
    throw std::invalid_argument(fmt::format("--out: {}: member{} {} still running (another sweep's process holds {}); "
                                            "wait for it to end or stop it, then rerun",
                                            directory.string(), live.size() > 1 ? "s are" : " is",
                                            fmt::join(live, ", "), study::kLockFile));

  // This rank's members; finished ones are kept as they are.
  std::vector<MemberOutcome> outcomes(members.size());
  std::vector<std::size_t> mine, to_run;
  for (std::size_t m = 0; m < members.size(); ++m) {
    if (static_cast<int>(m % static_cast<std::size_t>(ranks.size())) != ranks.rank()) continue;
    mine.push_back(m);
    if (!afresh[m] && study::run_finished(directory / "members" / members[m].name)) {
      outcomes[m] = study::read_exit_record(directory / "logs" / (members[m].name + ".json")).value_or(MemberOutcome{});
      outcomes[m].status = MemberStatus::finished;
      outcomes[m].exit_code = kExitOk;
    } else {
      to_run.push_back(m);
    }
  }
  if (mine.size() > to_run.size())
    std::cout << fmt::format("sweep: {} of {} members already finished", mine.size() - to_run.size(), mine.size())
              << std::endl;

  const auto& stop = install_interrupt_handlers();
  const auto publish = [&] {
    for (std::size_t m = 0; m < members.size(); ++m)
      if (outcomes[m].status == MemberStatus::finished && !outcomes[m].figures)
        outcomes[m].figures = study::read_member_figures(directory / "members" / members[m].name,
                                                          scenes[m].average_window, scenes[m].box_area);
    study::write_sweep_table(directory / "table.csv", study, members, outcomes);
  };
  const std::string rank_tag = ranks.size() > 1 ? fmt::format(" [rank {}]", ranks.rank()) : std::string();
  run_members(study, members, to_run, afresh, directory, options.jobs, rank_tag, outcomes, stop, [&](std::size_t) {
    if (ranks.size() == 1) publish();  // the table follows the sweep as it goes
  });

  ranks.gather(outcomes, mine);
  const int signal_number = ranks.max_over_ranks(stop.load());
  if (ranks.rank() == 0) {
    publish();
    study::write_sweep_report(directory, regenerate_command(options), study, members, outcomes);
    std::cout << "sweep: wrote " << (directory / "table.csv").string() << " and "
              << (directory / "report.md").string() << std::endl;
  }
  if (signal_number != 0) return interrupted_exit_code(signal_number);
  const bool any_failed = std::any_of(outcomes.begin(), outcomes.end(), [](const MemberOutcome& outcome) {
    return outcome.status == MemberStatus::failed;
  });
  return ranks.max_over_ranks(any_failed ? kExitMembersFailed : kExitOk);
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* command = app.add_subcommand("sweep", "Run every member of a study (points x packings) and tabulate them");
  command->add_option("study", options->study_path, "Study file (JSON)")->required()->check(CLI::ExistingFile);
  command->add_option("--out", options->out_directory, "Output folder (rerun into it to resume)")->required();
  command->add_option("--jobs", options->jobs, "Members run at the same time (per MPI rank), default 1")
      ->check(CLI::PositiveNumber);
  command->add_flag("--force", options->force,
                    "Rerun afresh the members whose scene changed since they ran (refused without it)");
  command->callback([options, &exit_code] { exit_code = sweep(*options); });
}

}  // namespace shearbox::cli
