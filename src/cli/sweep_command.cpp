// shearbox sweep STUDY --out DIR [--jobs N] [--force]: the options; the sweep is study/sweep.h.
#include "cli/backends.h"
#include "cli/commands.h"
#include "study/interrupts.h"
#include "study/sweep.h"

namespace shearbox::cli {

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<study::SweepRequest>();
  CLI::App* command = app.add_subcommand("sweep", "Run every member of a study (points x packings) and tabulate them");
  command->add_option("study", request->study_path, "Study file (JSON)")->required()->check(CLI::ExistingFile);
  command->add_option("--out", request->out_directory, "Output folder (rerun into it to resume)")->required();
  command->add_option("--jobs", request->jobs, "Members run at the same time (per MPI rank), default 1")
      ->check(CLI::PositiveNumber);
  command->add_flag("--force", request->force,
                    "Rerun afresh the members whose scene changed since they ran (refused without it)");
  command->callback([request, &exit_code] {
    request->backends = backend_names();
    exit_code = study::run_sweep(*request, study::install_interrupt_handlers());
  });
}

}  // namespace shearbox::cli
