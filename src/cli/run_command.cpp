// shearbox run SCENE [--backend dem] --out DIR: one run of the scene's protocol, with the rules
// of the output folder (report/run_directory.h) and the checkpoints of a direct-shear run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/backends.h"
#include "cli/commands.h"
#include "liggghts/liggghts_backend.h"
#include "protocol/direct_shear_setup.h"
#include "protocol/free_protocol.h"
#include "protocol/particle_memory.h"
#include "protocol/step_counts.h"
#include "protocol/world_builder.h"
#include "report/atomic_file.h"
#include "report/output_writer.h"
#include "report/run_checkpoint.h"
#include "study/interrupts.h"
#include "study/run_directory.h"
#include "study/scene_overrides.h"
#include "report/run_summary.h"
#include "scene/json_reader.h"
#include "scene/packing_state.h"
#include "scene/scene_error.h"

namespace shearbox::cli {
namespace {

struct RunOptions {
  std::string scene_path;
  std::string backend = "dem";
  std::string out_directory;
  int threads = 0;
  bool vtk = false;
  bool vtk_contacts = false;
  int vtk_every = 20;
  std::string save_state_path;
  std::string from_state_path;
  std::vector<std::string> overrides;
  bool force = false;             // overwrite a finished or unfinished run in the folder
  bool resume = false;            // continue an unfinished run
  double checkpoint_every = 0.0;  // s, simulated; 0: only on interrupt
  liggghts::LaunchOptions liggghts;  // --ranks, --mpirun (backend liggghts)
};

std::array<Eigen::Vector3d, 2> to_region(const std::array<scene::Vec3, 2>& region) {
  return {Eigen::Vector3d(region[0][0], region[0][1], region[0][2]),
          Eigen::Vector3d(region[1][0], region[1][1], region[1][2])};
}

std::string checkpoint_path(const RunOptions& options) {
  return options.out_directory + "/" + study::kCheckpointFile;
}

// Locks and prepares the --out folder (study/run_directory.h decides what it holds allows);
// nullptr when there is nothing to do. `exact_resume`: the engine's capability.
std::unique_ptr<study::RunFolderLock> prepare_out_directory(const RunOptions& options, const scene::SceneSpec& scene,
                                                            bool exact_resume,
                                                            std::optional<report::RunCheckpoint>& resume) {
  const study::OutFolderRequest request{options.out_directory,          options.force,
                                        options.resume,                 options.backend,
                                        !options.from_state_path.empty(), options.vtk || options.vtk_contacts,
                                        exact_resume};
  return study::prepare_out_directory(request, scene::scene_hash(scene), resume);
}

// Each builds the world and the engine (every check that needs the time step is done), then
// prepares the folder, runs and writes; returns the exit code.
int run_free_protocol(const RunOptions& options, const scene::SceneSpec& scene) {
  protocol::check_particle_memory(scene);
  protocol::WorldDefinition built = protocol::build_world(scene);
  clump::Random random(scene.seed);
  for (std::size_t p = 0; p < scene.particles.size(); ++p)
    protocol::insert_population(scene, p, to_region(*scene.particles[p].insertion_region), 1.0, random, built);
  const auto engine = make_engine(options.backend, built, scene, options.threads);
  std::optional<report::RunCheckpoint> no_checkpoint;
  const auto lock = prepare_out_directory(options, scene, engine->capabilities().exact_resume, no_checkpoint);
  if (!lock) return kExitOk;
  report::OutputWriter writer(options.out_directory, scene, built);
  writer.set_stop_flag(&study::install_interrupt_handlers());
  if (options.vtk || options.vtk_contacts) writer.enable_vtk(options.vtk_contacts, options.vtk_every);
  const protocol::FreeRunResult result = protocol::run_free(*engine, built, scene, writer);
  writer.finish();
  report::write_summary(options.out_directory, report::free_run_summary(result, *engine, scene));
  return result.interrupted ? study::interrupted_exit_code(study::install_interrupt_handlers().load()) : kExitOk;
}

int run_direct_shear_protocol(const RunOptions& options, const scene::SceneSpec& scene,
                              const std::optional<scene::PackingState>& state) {
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, state ? &*state : nullptr);
  const auto engine = make_engine(options.backend, world.built, scene, options.threads);
  protocol::check_step_counts(scene, engine->time_step());
  protocol::DirectShearOptions shear_options = protocol::prepare_engine(*engine, world, scene);
  std::optional<report::RunCheckpoint> resumed;
  const auto lock = prepare_out_directory(options, scene, engine->capabilities().exact_resume, resumed);
  if (!lock) return kExitOk;
  const report::RunCheckpoint* resume = resumed ? &*resumed : nullptr;
  if (!options.save_state_path.empty())
    shear_options.after_loading = [&](const protocol::Engine& loaded, double plate_velocity) {
      report::write_file_atomically(options.save_state_path,
                                    scene::print_packing_state(protocol::packing_state(loaded, world, scene, plate_velocity)));
    };
  report::OutputWriter writer(options.out_directory, scene, world.built, resume ? &resume->outputs : nullptr);
  writer.set_stop_flag(&study::install_interrupt_handlers());
  if (options.vtk || options.vtk_contacts) writer.enable_vtk(options.vtk_contacts, options.vtk_every);
  const std::string hash = scene::scene_hash(scene);
  shear_options.checkpoint_every = options.checkpoint_every;
  shear_options.write_checkpoint = [&](const protocol::DirectShearCheckpoint& shear) {
    const report::RunCheckpoint checkpoint{hash, engine->backend_name(), state.has_value(), writer.mark(), shear};
    report::write_file_atomically(checkpoint_path(options), report::print_run_checkpoint(checkpoint));
  };
  if (resume) shear_options.resume = &resume->shear;
  const protocol::DirectShearResult result =
      protocol::run_direct_shear(*engine, world.built, world.walls, scene, shear_options, writer);
  writer.finish();
  report::write_summary(options.out_directory, report::direct_shear_summary(result, *engine, scene));
  if (result.interrupted)
    std::fprintf(stderr, "interrupted: %s written; continue with --resume\n", checkpoint_path(options).c_str());
  else
    std::filesystem::remove(checkpoint_path(options));  // a finished run needs none
  return result.interrupted ? study::interrupted_exit_code(study::install_interrupt_handlers().load()) : kExitOk;
}

// The exit code.
int run(const RunOptions& options) {
  study::install_interrupt_handlers();  // from the start: a signal during the set-up stops the run at its first step
  const scene::SceneSpec scene = scene::load_scene(options.scene_path, study::scene_overrides(options.overrides));
  const bool state_options = !options.save_state_path.empty() || !options.from_state_path.empty();
  const bool free = scene.protocol.type == scene::ProtocolType::free;
  if (state_options && free)
    throw std::invalid_argument("--save-state/--from-state: only the direct_shear protocol has a loaded packing");
  if (options.checkpoint_every > 0.0 && free)
    throw std::invalid_argument("--checkpoint-every: only the direct_shear protocol writes checkpoints");
  if (options.backend == kLiggghtsBackend) {
    liggghts::check_liggghts_request(scene, {!options.save_state_path.empty(), !options.from_state_path.empty(),
                                             options.resume, options.checkpoint_every > 0.0,
                                             options.vtk || options.vtk_contacts},
                                     options.liggghts);
    std::optional<report::RunCheckpoint> no_checkpoint;  // check_liggghts_request refuses --resume
    const auto lock = prepare_out_directory(options, scene, false, no_checkpoint);
    if (!lock) return kExitOk;
    liggghts::run_liggghts_direct_shear(scene, options.out_directory, options.liggghts);
    return kExitOk;
  }
  if (!options.save_state_path.empty()) report::check_writable(options.save_state_path, "--save-state");
  std::optional<scene::PackingState> state;
  if (!options.from_state_path.empty()) {
    state = scene::load_packing_state(options.from_state_path);
    scene::check_packing_identity(*state, scene, options.from_state_path);
  }
  return free ? run_free_protocol(options, scene) : run_direct_shear_protocol(options, scene, state);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "Run a scene's protocol and write its results");
  command->add_option("scene", options->scene_path, "Scene file (JSON)")->required()->check(CLI::ExistingFile);
  command->add_option("--backend", options->backend, "Engine: dem, bullet, liggghts (docs/liggghts.md)")->check(CLI::IsMember(backend_names()));
  command->add_option("--out", options->out_directory, "Output folder")->required();
  command->add_option("--threads", options->threads, "OpenMP threads (default: numerics.dem.threads)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--vtk", options->vtk, "Write VTK files for ParaView into DIR/vtk (particles, box panels)");
  command->add_flag("--vtk-contacts", options->vtk_contacts, "Also write the contacts with their normal force");
  command->add_option("--vtk-every", options->vtk_every, "Records between VTK files (default 20)")
      ->check(CLI::PositiveNumber);
  command->add_option("--save-state", options->save_state_path, "Write the packing after loading to FILE (JSON)");
  command->add_option("--from-state", options->from_state_path,
                      "Shear the packing in FILE (from --save-state) instead of growing and loading one")
      ->check(CLI::ExistingFile);
  auto* force = command->add_flag("--force", options->force,
                                  "Overwrite the run in --out (finished or not): its files are removed first");
  command->add_flag("--resume", options->resume,
                    "Continue the unfinished run in --out from its last checkpoint (same scene and --set options)")
      ->excludes(force);
  command->add_option("--checkpoint-every", options->checkpoint_every,
                      "Write DIR/checkpoint.json every T simulated seconds (direct_shear; one is also written "
                      "on an interrupt)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            double seconds = 0.0;
            const bool positive = CLI::detail::lexical_cast(text, seconds) && std::isfinite(seconds) && seconds > 0.0;
            return positive ? std::string() : "must be a finite number of seconds > 0 (got " + text + ")";
          },
          "POSITIVE"));
  command->add_option("--ranks", options->liggghts.ranks, "MPI ranks of the liggghts backend (mpirun -np N)")
      ->check(CLI::PositiveNumber);
  command->add_option("--mpirun", options->liggghts.mpirun,
                      "Launcher command line for the liggghts backend, replacing `mpirun -np N` (e.g. \"srun -n 64\")");
  add_override_option(*command, options->overrides);
  command->callback([options, &exit_code] { exit_code = run(*options); });
}

}  // namespace shearbox::cli
