// `shearbox stress`: its options; the work is study/stress.h.
#include "cli/backends.h"
#include "cli/commands.h"
#include "cli/elementary_runner.h"
#include "study/stress.h"

namespace shearbox::cli {

void add_stress_command(CLI::App& app, int& exit_code) {
  const auto options = std::make_shared<study::StressRequest>();
  CLI::App* command = app.add_subcommand(
      "stress", "Run a direct shear scene and the elementary cases at the edges of the input range");
  command->add_option("--scene", options->scene_path, "Scene file (JSON, direct_shear protocol)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  add_backends_option(*command, options->backends, "Engines, comma-separated");
  command->add_option("--out", options->out_directory, "Output folder (report.md, stress.json, runs/)")->required();
  command->add_option("--cases", options->only, "Only these cases (comma-separated names; see report.md)")
      ->delimiter(',');
  command->add_flag("--skip-elementary", options->skip_elementary, "Leave out the elementary cases");
  command->add_option("--time-limit", options->time_limit_s, "Seconds per run before it is interrupted")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--threads", options->threads, "OpenMP threads of the DEM runs")->check(CLI::NonNegativeNumber);
  add_override_option(*command, options->overrides);
  command->callback([options, &exit_code] {
    check_distinct_backends(options->backends);
    options->elementary = run_elementary_cases_on;
    exit_code = study::run_stress(*options);
  });
}

}  // namespace shearbox::cli
