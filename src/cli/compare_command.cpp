// `shearbox compare SCENE --backends dem,bullet --out DIR`: the scene's direct shear test on each
// engine, from one packing (default) or from each engine's own, with the elementary cases of
// each engine; the report is DIR/report.md (report/compare_report.h). Each engine runs as a
// child `shearbox run` into DIR/runs/BACKEND, so a failure stays in its folder.
// With `--seeds N` every engine pours its own packing on seeds 1..N (DIR/runs/BACKEND-seedK) and
// the report gives each figure's mean, spread and the engines' differences with Welch's interval:
// the way to bring in LIGGGHTS, which cannot shear another engine's packing.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli/backends.h"
#include "cli/commands.h"
#include "cli/elementary_runner.h"
#include "core/engine.h"
#include "liggghts/liggghts_elementary.h"
#include "report/compare_report.h"
#include "report/povray_snapshot.h"
#include "report/subprocess.h"
#include "scene/packing_state.h"

namespace shearbox::cli {
namespace {

struct CompareOptions {
  std::string scene_path;
  std::string backends = "dem,bullet";
  std::string out_directory;
  bool own_packing = false;
  bool skip_elementary = false;
  bool skip_snapshot = false;
  int threads = 0;
  int seeds = 0;  // > 0: own pours on seeds 1..seeds
  std::vector<std::string> overrides;
};

std::vector<std::string> split_backends(const std::string& text) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    const std::vector<std::string> known = backend_names();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw std::invalid_argument(fmt::format("--backends: unknown backend '{}' (known: {})", name,
                                              fmt::join(known, ", ")));
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw std::invalid_argument(fmt::format("--backends: '{}' is given twice", name));
    names.push_back(name);
    start = comma + 1;
  }
  return names;
}

report::RunRequest run_request(const CompareOptions& options, const std::string& backend,
                               const std::filesystem::path& out) {
  report::RunRequest request;
  request.executable = report::current_executable();
  request.scene = options.scene_path;
  request.backend = backend;
  request.out = out;
  request.overrides = options.overrides;
  if (options.threads > 0) request.arguments = {"--threads", std::to_string(options.threads)};
  return request;
}

std::string command_line(const CompareOptions& options) {
  std::vector<std::string> argv{"shearbox", "compare", options.scene_path, "--backends", options.backends, "--out",
                                options.out_directory};
  if (options.own_packing) argv.push_back("--own-packing");
  if (options.skip_elementary) argv.push_back("--skip-elementary");
  if (options.skip_snapshot) argv.push_back("--skip-snapshot");
  if (options.seeds > 0) argv.insert(argv.end(), {"--seeds", std::to_string(options.seeds)});
  if (options.threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(options.threads)});
  for (const std::string& set : options.overrides) argv.insert(argv.end(), {"--set", set});
  return report::shell_command(argv);
}

int run_compare(const CompareOptions& options) {
  const scene::SceneSpec scene = scene::load_scene(options.scene_path, to_overrides(options.overrides));
  if (scene.protocol.type != scene::ProtocolType::direct_shear)
    throw std::invalid_argument("compare: " + options.scene_path + ": /protocol/type must be \"direct_shear\"");
  const std::vector<std::string> backends = split_backends(options.backends);
  const bool with_liggghts = std::find(backends.begin(), backends.end(), kLiggghtsBackend) != backends.end();
  if (with_liggghts && options.seeds < 3)
    throw std::invalid_argument("--backends liggghts: LIGGGHTS cannot shear another engine's packing; pass --seeds N "
                                "(N >= 3): every engine then pours its own packing on seeds 1..N");
  const std::filesystem::path out = options.out_directory;
  std::filesystem::create_directories(out / "runs");

  report::CompareInputs inputs;
  inputs.scene_path = options.scene_path;
  inputs.command_line = command_line(options);
  inputs.shared_packing = !options.own_packing && options.seeds == 0;
  inputs.seeds = options.seeds;
  std::filesystem::path snapshot_state;
  int exit_code = kExitOk;
  auto note_failure = [&exit_code](const std::string& what, const report::RunOutcome& run) {
    if (run.exit_code == 0) return;
    std::fprintf(stderr, "compare: the %s run failed (exit %d): see %s/stderr.txt\n", what.c_str(), run.exit_code,
                 run.folder.directory.c_str());
    exit_code = kExitNumericalFailure;
  };

  if (inputs.shared_packing) {
    const std::filesystem::path packing = out / "packing.json";
    report::RunRequest request = run_request(options, "dem", out / "runs" / "packing");
    request.arguments.insert(request.arguments.end(), {"--save-state", packing.string()});
    std::fprintf(stderr, "compare: growing and loading the packing (dem)\n");
    inputs.packing_run = report::run_shearbox(request);
    note_failure("packing", *inputs.packing_run);
    if (inputs.packing_run->exit_code != 0 || !std::filesystem::exists(packing))
      throw protocol::NumericalFailure("compare: no packing was made; see " +
                                       inputs.packing_run->folder.directory.string() + "/stderr.txt");
    snapshot_state = packing;
  }
  for (const std::string& backend : backends) {
    report::RunRequest request = run_request(options, backend, out / "runs" / backend);
    if (inputs.shared_packing) {
      request.arguments.insert(request.arguments.end(), {"--from-state", snapshot_state.string()});
    } else if (options.seeds == 0) {
      const std::filesystem::path own = out / ("packing-" + backend + ".json");
      request.arguments.insert(request.arguments.end(), {"--save-state", own.string()});
      if (snapshot_state.empty()) snapshot_state = own;
    }
    report::CompareBackendRun run;
    run.backend = backend;
    if (options.seeds > 0) {
      // Own pours: no shared state; the first seed's packing of a backend that can write one is the snapshot's.
      request.arguments.clear();
      if (options.threads > 0) request.arguments = {"--threads", std::to_string(options.threads)};
      for (int seed = 1; seed <= options.seeds; ++seed) {
        report::RunRequest seeded = request;
        seeded.out = out / "runs" / fmt::format("{}-seed{}", backend, seed);
        seeded.overrides.insert(seeded.overrides.end(), {"/protocol/packing=pour", fmt::format("/seed={}", seed)});
        if (seed == 1 && backend != kLiggghtsBackend && snapshot_state.empty()) {
          snapshot_state = out / ("packing-" + backend + ".json");
          seeded.arguments.insert(seeded.arguments.end(), {"--save-state", snapshot_state.string()});
        }
        std::fprintf(stderr, "compare: %s, seed %d (its own pour)\n", backend.c_str(), seed);
        run.seed_runs.push_back(report::run_shearbox(seeded));
        note_failure(fmt::format("{} seed {}", backend, seed), run.seed_runs.back());
      }
      run.run = run.seed_runs.front();
    } else {
      std::fprintf(stderr, "compare: shearing on %s\n", backend.c_str());
      run.run = report::run_shearbox(request);
      note_failure(backend, run.run);
    }
    if (!options.skip_elementary) {
      std::fprintf(stderr, "compare: elementary cases on %s\n", backend.c_str());
      // LIGGGHTS runs each case as a deck of its own in DIR/runs/liggghts-elementary.
      run.elementary = backend == kLiggghtsBackend
                           ? liggghts::run_liggghts_elementary_cases({}, scene.numerics.dem, {},
                                                                     out / "runs" / "liggghts-elementary")
                           : run_elementary_cases_on(backend, scene, protocol::ElementaryParameters{});
    }
    inputs.backends.push_back(std::move(run));
  }

  if (options.skip_snapshot) {
    inputs.snapshot_note = "Snapshot: skipped (--skip-snapshot).";
  } else if (!std::filesystem::exists(snapshot_state)) {
    inputs.snapshot_note = "Snapshot: no packing state was written.";
  } else {
    report::write_packing_snapshot(out / "packing.png", scene, scene::load_packing_state(snapshot_state.string()));
    inputs.snapshot_png = "packing.png";
    inputs.snapshot_note = fmt::format(
        "The packing after loading ({}), rendered by POV-Ray from `{}`: spheres coloured by clump, the box's panels "
        "translucent (the y- side left out), the plate where loading left it. Like the paper's Fig. 3.",
        inputs.shared_packing ? "the shared packing" : "the " + backends.front() + " engine's own packing",
        snapshot_state.filename().string());
  }
  report::write_compare_report(out, inputs);
  std::fprintf(stderr, "compare: %s written\n", (out / "report.md").c_str());
  return exit_code;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  const auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "Run a direct shear scene on several engines from one packing and report the differences");
  command->add_option("scene", options->scene_path, "Scene file (JSON, direct_shear protocol)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--backends", options->backends, "Engines, comma-separated; the first is the reference")
      ->capture_default_str();
  command->add_option("--out", options->out_directory, "Output folder (report.md, runs/, charts)")->required();
  command->add_flag("--own-packing", options->own_packing,
                    "Each engine grows and loads its own packing (default: one DEM packing for all)");
  command->add_flag("--skip-elementary", options->skip_elementary, "Leave out the elementary cases");
  command->add_flag("--skip-snapshot", options->skip_snapshot, "Leave out the POV-Ray picture of the packing");
  command->add_option("--threads", options->threads, "OpenMP threads of the DEM runs")->check(CLI::NonNegativeNumber);
  command->add_option("--seeds", options->seeds,
                      "Each engine pours its own packing on seeds 1..N; mean, spread and Welch intervals (needed "
                      "with liggghts, N >= 3)")
      ->check(CLI::PositiveNumber);
  add_override_option(*command, options->overrides);
  command->callback([options, &exit_code] { exit_code = run_compare(*options); });
}

}  // namespace shearbox::cli
