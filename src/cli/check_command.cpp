// `shearbox check SCENE [--set P=V]...`: validates a scene and prints it resolved (defaults
// filled in, similarity scale applied). A bad scene throws SceneError, which main turns into
// exit code 2 with one line per issue on stderr. A direct-shear scene is also built on the DEM
// engine, as `run` builds it, for the checks that need its time step (the step counts), so
// `check` refuses what `run` refuses.
#include <iostream>
#include <memory>

#include "cli/backends.h"
#include "cli/commands.h"
#include "study/scene_overrides.h"
#include "protocol/direct_shear_setup.h"
#include "protocol/step_counts.h"

namespace shearbox::cli {

void add_check_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string scene_path;
    std::vector<std::string> overrides;
  };
  // Shared with the callback, which runs after this function has returned.
  const auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("check", "Validate a scene and print it resolved (defaults filled in, scale applied)");
  command->add_option("SCENE", options->scene_path, "Scene file (JSON)")->required();
  add_override_option(*command, options->overrides);
  command->callback([options, &exit_code] {
    const scene::SceneSpec scene = scene::load_scene(options->scene_path, study::scene_overrides(options->overrides));
    if (scene.protocol.type == scene::ProtocolType::direct_shear) {
      const protocol::DirectShearWorld world = protocol::build_direct_shear_world(scene, nullptr);
      protocol::check_step_counts(scene, make_engine("dem", world.built, scene, 1)->time_step());
    }
    std::cout << scene::print_scene(scene) << '\n';
    exit_code = kExitOk;
  });
}

}  // namespace shearbox::cli
