// `shearbox compare`: its options; the work is study/compare.h.
#include "cli/backends.h"
#include "cli/commands.h"
#include "cli/elementary_runner.h"
#include "liggghts/liggghts_elementary.h"
#include "study/compare.h"

namespace shearbox::cli {

void add_compare_command(CLI::App& app, int& exit_code) {
  const auto options = std::make_shared<study::CompareRequest>();
  CLI::App* command = app.add_subcommand(
      "compare", "Run a direct shear scene on several engines from one packing and report the differences");
  command->add_option("scene", options->scene_path, "Scene file (JSON, direct_shear protocol)")
      ->required()
      ->check(CLI::ExistingFile);
  add_backends_option(*command, options->backends, "Engines, comma-separated; the first is the reference");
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
  command->callback([options, &exit_code] {
    check_distinct_backends(options->backends);
    // LIGGGHTS runs each case as a deck of its own in DIR/runs/liggghts-elementary.
    const std::filesystem::path liggghts_cases = std::filesystem::path(options->out_directory) / "runs" / "liggghts-elementary";
    options->elementary = [liggghts_cases](const std::string& backend, const scene::SceneSpec& scene,
                                           const protocol::ElementaryParameters& parameters) {
      return backend == kLiggghtsBackend
                 ? liggghts::run_liggghts_elementary_cases(parameters, scene.numerics.dem, {}, liggghts_cases)
                 : run_elementary_cases_on(backend, scene, parameters);
    };
    exit_code = study::run_compare(*options);
  });
}

}  // namespace shearbox::cli
