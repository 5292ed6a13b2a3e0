#include "study/sweep.h"

#include <algorithm>
#include <cstdlib>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <iostream>
#include <nlohmann/json.hpp>

#include "report/atomic_file.h"
#include "report/subprocess.h"

#include "study/exit_codes.h"
#include "study/interrupts.h"
#include "study/process_pool.h"
#include "study/run_directory.h"
#include "study/run_folder.h"
#include "study/scene_overrides.h"
#include "study/study_spec.h"
#include "study/sweep_report.h"
#include "study/sweep_results.h"
#include "scene/json_reader.h"
#include "scene/scene_error.h"
#include "scene/scene_parser.h"

#ifdef SHEARBOX_HAVE_MPI
#include <mpi.h>
#endif

namespace shearbox::study {
namespace {

namespace fs = std::filesystem;

// What a member's figures need from its resolved scene.
struct MemberScene {
  std::array<double, 2> average_window{};  // m
  double box_area = 0.0;                   // m^2
  std::string hash;                        // scene::scene_hash of the resolved scene
};

// Loads every member's scene (base + overrides) so a bad override stops the sweep before any run.
std::vector<MemberScene> check_member_scenes(const StudySpec& study,
                                             const std::vector<StudyMember>& members) {
  std::vector<MemberScene> scenes;
  std::vector<scene::SceneIssue> issues;
  for (const auto& member : members) {
    try {
      const scene::SceneSpec spec = scene::load_scene(study.scene_path.string(), scene_overrides(member.set_arguments));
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
nlohmann::json describe_sweep(const StudySpec& study, const std::vector<StudyMember>& members,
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

// `text` with each placeholder replaced by its value.
std::string expand_placeholders(std::string text, const std::vector<std::pair<std::string, std::string>>& values) {
  for (const auto& [placeholder, value] : values)
    for (std::size_t at = 0; (at = text.find(placeholder, at)) != std::string::npos; at += value.size())
      text.replace(at, placeholder.size(), value);
  return text;
}

// The member's `shearbox run`: an unfinished run in its folder is continued (--resume) and its
// log appended to, unless `afresh` (its scene changed: --force). The member dies with the sweep,
// so no orphan writes on after a `kill -9` of the sweep.
ProcessTask member_task(const StudySpec& study, const StudyMember& member, const fs::path& directory, bool afresh) {
  const fs::path out = directory / "members" / member.name;
  const bool resume = fs::exists(out) && !afresh;
  ProcessTask task;
  task.name = "member " + member.name;
  task.argv = {"/proc/self/exe", "run", study.scene_path.string(), "--out", out.string(), "--backend", study.backend};
  if (resume) task.argv.push_back("--resume");
  if (afresh) task.argv.push_back("--force");
  for (const std::string& argument : study.run_arguments)
    task.argv.push_back(expand_placeholders(argument, {{"{seed}", std::to_string(member.seed)},
                                                       {"{dir}", directory.string()},
                                                       {"{member}", out.string()}}));
  for (const auto& set : member.set_arguments) {
    task.argv.push_back("--set");
    task.argv.push_back(set);
  }
  task.options.stdout_path = directory / "logs" / (member.name + ".log");
  task.options.append_output = resume;
  task.options.stderr_to_stdout = true;
  task.options.stdin_from_null = true;
  task.options.die_with_parent = true;
  return task;
}

// The outcome of a member from how its process ended.
MemberOutcome outcome_of(const report::ProcessResult& process) {
  MemberOutcome outcome;
  outcome.wall_time_s = process.wall_time_s;
  outcome.exit_code = process.exit_code;
  if (outcome.exit_code == kExitOk) {
    outcome.status = MemberStatus::finished;
  } else if (outcome.exit_code == 129 || outcome.exit_code == 130 || outcome.exit_code == 143 || process.signal != 0) {
    outcome.status = MemberStatus::interrupted;
  } else {
    outcome.status = MemberStatus::failed;
  }
  return outcome;
}

// Runs `mine` (member indices) `jobs` at a time in the pool; on SIGINT/SIGTERM the pool forwards
// the signal to the running members, waits for them, starts no other. `on_done(member)` follows
// each member's end.
template <typename OnDone>
void run_members(const StudySpec& study, const std::vector<StudyMember>& members,
                 const std::vector<std::size_t>& mine, const std::vector<bool>& afresh, const fs::path& directory,
                 int jobs, const std::string& rank_tag, std::vector<MemberOutcome>& outcomes,
                 const std::atomic<int>& stop, OnDone&& on_done) {
  std::vector<ProcessTask> tasks;
  for (const std::size_t m : mine) tasks.push_back(member_task(study, members[m], directory, afresh[m]));
  PoolCallbacks callbacks;
  callbacks.on_start = [&](std::size_t t) {
    const StudyMember& member = members[mine[t]];
    std::cout << fmt::format("sweep{}: start {} ({})", rank_tag, member.name, study.points[member.point].label())
              << std::endl;
  };
  callbacks.on_done = [&](std::size_t t, const report::ProcessResult& process) {
    const std::size_t m = mine[t];
    outcomes[m] = outcome_of(process);
    write_exit_record(directory / "logs" / (members[m].name + ".json"), outcomes[m]);
    std::cout << fmt::format("sweep{}: {} {} after {:.1f} s (exit {})", rank_tag, members[m].name,
                             status_name(outcomes[m].status), process.wall_time_s, outcomes[m].exit_code)
              << std::endl;
    on_done(m);
  };
  run_pool(tasks, jobs, &stop, callbacks);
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

std::string regenerate_command(const SweepRequest& options) {
  return fmt::format("shearbox sweep {} --out {} --jobs {}", options.study_path, options.out_directory, options.jobs);
}

}  // namespace

int run_sweep(const SweepRequest& options, const std::atomic<int>& stop) {
  const StudySpec study = load_study(options.study_path);
  const std::vector<std::string>& backends = options.backends;
  if (std::find(backends.begin(), backends.end(), study.backend) == backends.end())
    throw scene::SceneError(std::vector<scene::SceneIssue>{{"/backend", "must be one of " + fmt::format("{}", fmt::join(backends, ", ")) +
                                              " (got \"" + study.backend + "\")"}});
  const std::vector<StudyMember> members = expand_members(study);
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
    if (run_folder_locked((directory / "members" / members[m].name).string())) live.push_back(members[m].name);
  }
  if (!live.empty())
    throw std::invalid_argument(fmt::format("--out: {}: member{} {} still running (another sweep's process holds {}); "
                                            "wait for it to end or stop it, then rerun",
                                            directory.string(), live.size() > 1 ? "s are" : " is",
                                            fmt::join(live, ", "), kLockFile));

  // This rank's members; finished ones are kept as they are.
  std::vector<MemberOutcome> outcomes(members.size());
  std::vector<std::size_t> mine, to_run;
  for (std::size_t m = 0; m < members.size(); ++m) {
    if (static_cast<int>(m % static_cast<std::size_t>(ranks.size())) != ranks.rank()) continue;
    mine.push_back(m);
    if (!afresh[m] && run_finished(directory / "members" / members[m].name)) {
      outcomes[m] = read_exit_record(directory / "logs" / (members[m].name + ".json")).value_or(MemberOutcome{});
      outcomes[m].status = MemberStatus::finished;
      outcomes[m].exit_code = kExitOk;
    } else {
      to_run.push_back(m);
    }
  }
  if (mine.size() > to_run.size())
    std::cout << fmt::format("sweep: {} of {} members already finished", mine.size() - to_run.size(), mine.size())
              << std::endl;

  const auto publish = [&] {
    for (std::size_t m = 0; m < members.size(); ++m)
      if (outcomes[m].status == MemberStatus::finished && !outcomes[m].figures)
        outcomes[m].figures = read_member_figures(directory / "members" / members[m].name,
                                                          scenes[m].average_window, scenes[m].box_area);
    write_sweep_table(directory / "table.csv", study, members, outcomes);
  };
  const std::string rank_tag = ranks.size() > 1 ? fmt::format(" [rank {}]", ranks.rank()) : std::string();
  run_members(study, members, to_run, afresh, directory, options.jobs, rank_tag, outcomes, stop, [&](std::size_t) {
    if (ranks.size() == 1) publish();  // the table follows the sweep as it goes
  });

  ranks.gather(outcomes, mine);
  const int signal_number = ranks.max_over_ranks(stop.load());
  if (ranks.rank() == 0) {
    publish();
    write_sweep_report(directory, regenerate_command(options), study, members, outcomes);
    std::cout << "sweep: wrote " << (directory / "table.csv").string() << " and "
              << (directory / "report.md").string() << std::endl;
  }
  if (signal_number != 0) return interrupted_exit_code(signal_number);
  const bool any_failed = std::any_of(outcomes.begin(), outcomes.end(), [](const MemberOutcome& outcome) {
    return outcome.status == MemberStatus::failed;
  });
  return ranks.max_over_ranks(any_failed ? kExitMembersFailed : kExitOk);
}

}  // namespace shearbox::study
