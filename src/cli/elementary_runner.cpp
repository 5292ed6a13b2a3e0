#include "cli/elementary_runner.h"

#include "cli/backends.h"

namespace shearbox::cli {

std::vector<protocol::ElementaryResult> run_elementary_cases_on(const std::string& backend,
                                                                const scene::SceneSpec& scene,
                                                                const protocol::ElementaryParameters& parameters) {
  const protocol::EngineFactory factory = [&](const protocol::WorldDefinition& world) {
    return make_engine(backend, world, scene, 1);
  };
  return protocol::run_elementary_cases(factory, parameters);
}

}  // namespace shearbox::cli
