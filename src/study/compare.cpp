#include "study/compare.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "study/scene_overrides.h"
#include "core/engine.h"
#include "report/compare_report.h"
#include "report/povray_snapshot.h"
#include "report/subprocess.h"
#include "study/exit_codes.h"
#include "study/run_folder.h"
#include "scene/packing_state.h"

namespace shearbox::study {
namespace {


RunRequest run_request(const CompareRequest& options, const std::string& backend,
                               const std::filesystem::path& out) {
  RunRequest request;
  request.executable = report::current_executable();
  request.scene = options.scene_path;
  request.backend = backend;
  request.out = out;
  request.overrides = options.overrides;
  request.arguments = threads_arguments(options.threads);
  return request;
}

std::string command_line(const CompareRequest& options) {
  std::vector<std::string> argv{"shearbox", "compare", options.scene_path, "--backends", fmt::format("{}", fmt::join(options.backends, ",")), "--out",
                                options.out_directory};
  if (options.own_packing) argv.push_back("--own-packing");
  if (options.skip_elementary) argv.push_back("--skip-elementary");
  if (options.skip_snapshot) argv.push_back("--skip-snapshot");
  if (options.seeds > 0) argv.insert(argv.end(), {"--seeds", std::to_string(options.seeds)});
  append_run_options(argv, options.threads, options.overrides);
  return report::shell_command(argv);
}

}  // namespace

int run_compare(const CompareRequest& options) {
  const scene::SceneSpec scene = load_direct_shear_scene("compare", options.scene_path, options.overrides);
  const std::vector<std::string>& backends = options.backends;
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
    RunRequest request = run_request(options, "dem", out / "runs" / "packing");
    request.arguments.insert(request.arguments.end(), {"--save-state", packing.string()});
    std::fprintf(stderr, "compare: growing and loading the packing (dem)\n");
    inputs.packing_run = run_shearbox(request);
    note_failure("packing", *inputs.packing_run);
    if (inputs.packing_run->exit_code != 0 || !std::filesystem::exists(packing))
      throw protocol::NumericalFailure("compare: no packing was made; see " +
                                       inputs.packing_run->folder.directory.string() + "/stderr.txt");
    snapshot_state = packing;
  }
  for (const std::string& backend : backends) {
    RunRequest request = run_request(options, backend, out / "runs" / backend);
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
      request.arguments = threads_arguments(options.threads);
      for (int seed = 1; seed <= options.seeds; ++seed) {
        RunRequest seeded = request;
        seeded.out = out / "runs" / fmt::format("{}-seed{}", backend, seed);
        seeded.overrides.insert(seeded.overrides.end(), {"/protocol/packing=pour", fmt::format("/seed={}", seed)});
        if (seed == 1 && backend != kLiggghtsBackend && snapshot_state.empty()) {
          snapshot_state = out / ("packing-" + backend + ".json");
          seeded.arguments.insert(seeded.arguments.end(), {"--save-state", snapshot_state.string()});
        }
        std::fprintf(stderr, "compare: %s, seed %d (its own pour)\n", backend.c_str(), seed);
        run.seed_runs.push_back(run_shearbox(seeded));
        note_failure(fmt::format("{} seed {}", backend, seed), run.seed_runs.back());
      }
      run.run = run.seed_runs.front();
    } else {
      std::fprintf(stderr, "compare: shearing on %s\n", backend.c_str());
      run.run = run_shearbox(request);
      note_failure(backend, run.run);
    }
    if (!options.skip_elementary) {
      std::fprintf(stderr, "compare: elementary cases on %s\n", backend.c_str());
      run.elementary = options.elementary(backend, scene, protocol::ElementaryParameters{});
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

}  // namespace shearbox::study
