// `shearbox check SCENE [--set P=V]...`: validates a scene and prints it resolved (defaults
// filled in, similarity scale applied). A bad scene throws SceneError, which main turns into
// exit code 2 with one line per issue on stderr.
#include <iostream>
#include <memory>

#include "cli/commands.h"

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
    const scene::SceneSpec scene = scene::load_scene(options->scene_path, to_overrides(options->overrides));
    std::cout << scene::print_scene(scene) << '\n';
    exit_code = kExitOk;
  });
}

}  // namespace shearbox::cli
