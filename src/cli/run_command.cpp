// shearbox run SCENE [--backend dem] --out DIR: one run of the scene's protocol.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/backends.h"
#include "cli/commands.h"
#include "cli/interrupts.h"
#include "protocol/direct_shear_setup.h"
#include "protocol/free_protocol.h"
#include "protocol/world_builder.h"
#include "report/atomic_file.h"
#include "report/output_writer.h"
#include "report/run_summary.h"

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
};

std::array<Eigen::Vector3d, 2> to_region(const std::array<scene::Vec3, 2>& region) {
  return {Eigen::Vector3d(region[0][0], region[0][1], region[0][2]),
          Eigen::Vector3d(region[1][0], region[1][1], region[1][2])};
}

// Each returns true when an interrupt stopped the run.
bool run_free_protocol(const RunOptions& options, const scene::SceneSpec& scene) {
  protocol::BuiltWorld built = protocol::build_world(scene);
  clump::Random random(scene.seed);
  for (std::size_t p = 0; p < scene.particles.size(); ++p)
    protocol::insert_population(scene, p, to_region(*scene.particles[p].insertion_region), 1.0, random, built);
  const auto engine = make_engine(options.backend, built.world, scene, options.threads);
  report::OutputWriter writer(options.out_directory, scene, built);
  writer.set_stop_flag(&install_interrupt_handlers());
  if (options.vtk || options.vtk_contacts) writer.enable_vtk(options.vtk_contacts, options.vtk_every);
  const protocol::FreeRunResult result = protocol::run_free(*engine, built.world, scene, writer);
  writer.finish();
  report::write_summary(options.out_directory, report::free_run_summary(result, *engine, scene));
  return result.interrupted;
}

bool run_direct_shear_protocol(const RunOptions& options, const scene::SceneSpec& scene) {
  std::optional<scene::PackingState> state;
  if (!options.from_state_path.empty()) state = scene::load_packing_state(options.from_state_path);
  const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, state ? &*state : nullptr);
  const auto engine = make_engine(options.backend, world.built.world, scene, options.threads);
  protocol::DirectShearOptions shear_options = protocol::prepare_engine(*engine, world, scene);
  if (!options.save_state_path.empty())
    shear_options.after_loading = [&](const protocol::Engine& loaded, double plate_velocity) {
      report::write_file_atomically(options.save_state_path,
                                    scene::print_packing_state(protocol::packing_state(loaded, world, scene, plate_velocity)));
    };
  report::OutputWriter writer(options.out_directory, scene, world.built);
  writer.set_stop_flag(&install_interrupt_handlers());
  if (options.vtk || options.vtk_contacts) writer.enable_vtk(options.vtk_contacts, options.vtk_every);
  const protocol::DirectShearResult result =
      protocol::run_direct_shear(*engine, world.built, world.walls, scene, shear_options, writer);
  writer.finish();
  report::write_summary(options.out_directory, report::direct_shear_summary(result, *engine, scene));
  return result.interrupted;
}

// The exit code.
int run(const RunOptions& options) {
  const scene::SceneSpec scene = scene::load_scene(options.scene_path, to_overrides(options.overrides));
  const bool state_options = !options.save_state_path.empty() || !options.from_state_path.empty();
  if (state_options && scene.protocol.type != scene::ProtocolType::direct_shear)
    throw std::invalid_argument("--save-state/--from-state: only the direct_shear protocol has a loaded packing");
  std::filesystem::create_directories(options.out_directory);
  const bool interrupted = scene.protocol.type == scene::ProtocolType::free ? run_free_protocol(options, scene)
                                                                            : run_direct_shear_protocol(options, scene);
  return interrupted ? interrupted_exit_code(install_interrupt_handlers().load()) : kExitOk;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "Run a scene's protocol and write its results");
  command->add_option("scene", options->scene_path, "Scene file (JSON)")->required()->check(CLI::ExistingFile);
  command->add_option("--backend", options->backend, "Engine")->check(CLI::IsMember(backend_names()));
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
  add_override_option(*command, options->overrides);
  command->callback([options, &exit_code] { exit_code = run(*options); });
}

}  // namespace shearbox::cli
