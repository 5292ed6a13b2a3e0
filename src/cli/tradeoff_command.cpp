// `shearbox tradeoff`: its options; the work is study/tradeoff.h.
#include "cli/backends.h"
#include "cli/commands.h"
#include "study/tradeoff.h"

namespace shearbox::cli {

void add_tradeoff_command(CLI::App& app, int& exit_code) {
  const auto options = std::make_shared<study::TradeoffRequest>();
  CLI::App* command = app.add_subcommand(
      "tradeoff", "Sweep each backend's accuracy knobs on several packings: error against wall time");
  command->add_option("scene", options->scene_path, "Scene file (JSON, direct_shear protocol)")
      ->required()
      ->check(CLI::ExistingFile);
  add_backends_option(*command, options->backends, "Backends to sweep, comma-separated (the DEM reference always runs)");
  command->add_option("--out", options->out_directory, "Output folder (report.md, runs/, charts)")->required();
  command->add_option("--seeds", options->seeds, "Packings per setting (scene seeds 1..N)")
      ->capture_default_str()
      ->check(CLI::Range(2, 100));
  command->add_option("--reference-fraction", options->reference_fraction,
                      "time_step_fraction of the reference DEM run")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 1.0));
  command->add_option("--settings", options->only, "Only these settings (comma-separated names; see report.md)")
      ->delimiter(',');
  command->add_option("--threads", options->threads, "OpenMP threads of the DEM runs")->check(CLI::NonNegativeNumber);
  command->add_option("--time-limit", options->time_limit_s, "Seconds per run before it is interrupted")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  add_override_option(*command, options->overrides);
  command->callback([options, &exit_code] {
    check_distinct_backends(options->backends);
    exit_code = study::run_tradeoff(*options);
  });
}

}  // namespace shearbox::cli
